"""A 4x4 FrozenLake from numpy arrays: olc's V* equals the optimal value this
test computes itself, exactly (value iteration in floats finds a policy; its
linear system is solved in Fractions; the Bellman optimality equation is then
checked exactly, which makes the value optimal whatever the floats did)."""

from fractions import Fraction

import numpy as np

import olc

LAKE = ["SFFF", "FHFH", "FFFH", "HFFG"]
LEFT, DOWN, RIGHT, UP = range(4)  # Gymnasium's action order
MOVES = {LEFT: (0, -1), DOWN: (1, 0), RIGHT: (0, 1), UP: (-1, 0)}
GAMMA = Fraction(9, 10)


def frozen_lake():
    """P[A, S, S'] as Fractions and R[S, A] (expected reward: 1 on entering G)."""
    size = len(LAKE)
    cells = [(r, c) for r in range(size) for c in range(size)]
    S, A = len(cells), len(MOVES)
    P = [[[Fraction(0)] * S for _ in range(S)] for _ in range(A)]
    R = [[Fraction(0)] * A for _ in range(S)]
    for s, (r, c) in enumerate(cells):
        for a in range(A):
            if LAKE[r][c] in "HG":  # terminal: stays, nothing more to earn
                P[a][s][s] = Fraction(1)
                continue
            # is_slippery: the intended direction or either perpendicular one.
            for slip in ((a - 1) % 4, a, (a + 1) % 4):
                dr, dc = MOVES[slip]
                nr, nc = min(max(r + dr, 0), size - 1), min(max(c + dc, 0), size - 1)
                t = nr * size + nc
                P[a][s][t] += Fraction(1, 3)
                if LAKE[nr][nc] == "G":
                    R[s][a] += Fraction(1, 3)
    return P, R


def q_values(P, R, V, s, gamma):
    return [R[s][a] + gamma * sum(P[a][s][t] * V[t] for t in range(len(V))) for a in range(len(P))]


def solve_exactly(M, b):
    """M x = b in Fractions (Gauss-Jordan with a non-zero pivot)."""
    n = len(b)
    rows = [list(M[i]) + [b[i]] for i in range(n)]
    for col in range(n):
        pivot = next(i for i in range(col, n) if rows[i][col] != 0)
        rows[col], rows[pivot] = rows[pivot], rows[col]
        for i in range(n):
            if i != col and rows[i][col] != 0:
                f = rows[i][col] / rows[col][col]
                rows[i] = [x - f * y for x, y in zip(rows[i], rows[col])]
    return [rows[i][n] / rows[i][i] for i in range(n)]


def optimal_value(P, R, gamma):
    A, S = len(P), len(R)
    Pf, Rf = np.array(P, dtype=float), np.array(R, dtype=float)
    V = np.zeros(S)
    for _ in range(2000):
        V = (Rf.T + float(gamma) * Pf @ V).max(axis=0)
    policy = (Rf.T + float(gamma) * Pf @ V).argmax(axis=0)
    # V = R_pi + gamma P_pi V, exactly.
    M = [[(1 if s == t else 0) - gamma * P[policy[s]][s][t] for t in range(S)] for s in range(S)]
    V = solve_exactly(M, [R[s][policy[s]] for s in range(S)])
    for s in range(S):  # Bellman optimality, exactly: V is V*
        assert V[s] == max(q_values(P, R, V, s, gamma)), s
    return V


def test_frozen_lake_optimal_value_is_exact():
    P, R = frozen_lake()
    expected = optimal_value(P, R, GAMMA)
    assert expected[0] > 0 and expected[15] == 0  # the start can reach G; G is terminal
    # P as numpy prints it (1/3 as a double: the importer snaps it back to
    # 1/3); R as Fractions (rewards are read as written, never snapped).
    P_float = np.array(P, dtype=float)
    R_exact = np.array(R, dtype=object)
    assert P_float.shape == (4, 16, 16) and R_exact.shape == (16, 4)
    pi = np.full((16, 4), 0.25)  # the uniform behaviour as a table
    instance = olc.from_arrays(P_float, R_exact, GAMMA, h=2, pi=pi, init=["0"])
    assert (instance.num_states, instance.num_actions, instance.gamma, instance.h) == (16, 4, GAMMA, 2)
    report = instance.analyse()
    V_star = report.per_state("V_star")
    assert len(V_star) == 16
    assert all(type(v) is Fraction for v in V_star)
    assert V_star == expected
    # The double run: its value iteration stops at 1e-11 relative to
    # max(1, reward range / (1 - gamma)) = 10 here (solvers/semi_mdp.cpp):
    # within 1e-10.
    doubles = instance.analyse(scalar="double").array("V_star")
    assert np.max(np.abs(doubles - np.array([float(v) for v in expected]))) <= 1e-10
