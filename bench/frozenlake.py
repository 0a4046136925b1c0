#!/usr/bin/python3
"""Gymnasium's FrozenLake, slippery, as an olc-mdp/1 instance with epsilon-greedy data.

The model is Gymnasium's env.P for FrozenLake-v1 (is_slippery=True) on its
standard 8x8 map (or 4x4 with --size 4): state s = row * size + col, named by
its number ("9"); actions left, down, right, up; each moves in its direction with
probability 1/3 and in each of the two perpendicular directions with 1/3, a
move off the grid staying put (directions that land on the same state are
summed). Gymnasium pays 1 on entering G, so r(s, a) is the probability of
entering G from s under a. Holes and the goal are absorbing with reward 0 under
every action, as in env.P, but written as ordinary states, not `terminal`:
every state then has all 4^h chunks (size^2 * 4^h supported pairs), the
workload index_bench.py wants.

The data is one stationary component started uniformly from every state, the
policy epsilon-greedy: (1 - epsilon) on a greedy action plus epsilon / 4 on
each action. The greedy action maximises Q* (value iteration in floats, ties
to the first action in the order above); it only picks the action, every
number written is exact ("p/q" strings). gamma 99/100, n = h.

  /usr/bin/python3 bench/frozenlake.py OUT.json --h 6 [--epsilon 1/5] [--size 8]
"""
import argparse
import json
import sys
from fractions import Fraction

MAPS = {
    4: ["SFFF", "FHFH", "FFFH", "HFFG"],
    8: ["SFFFFFFF", "FFFFFFFF", "FFFHFFFF", "FFFFFHFF", "FFFHFFFF", "FHHFFFHF", "FHFFHFHF", "FFFHFFFG"],
}
ACTIONS = ["left", "down", "right", "up"]  # Gymnasium's 0..3
MOVES = [(0, -1), (1, 0), (0, 1), (-1, 0)]  # (drow, dcol) per action


def model(size):
    """(transitions, rewards) as {s: {a: {t: Fraction}}} and {s: {a: Fraction}}, s, a, t indices."""
    grid = MAPS[size]
    transitions, rewards = {}, {}
    for s in range(size * size):
        row, col = divmod(s, size)
        transitions[s], rewards[s] = {}, {}
        for a in range(4):
            if grid[row][col] in "HG":  # absorbing, reward 0 (env.P: probability 1 back to s, done)
                transitions[s][a], rewards[s][a] = {s: Fraction(1)}, Fraction(0)
                continue
            law, reward = {}, Fraction(0)
            for b in ((a - 1) % 4, a, (a + 1) % 4):  # env.P's slip: the intended direction and its two neighbours
                r, c = row + MOVES[b][0], col + MOVES[b][1]
                t = r * size + c if 0 <= r < size and 0 <= c < size else s
                law[t] = law.get(t, 0) + Fraction(1, 3)
                reward += Fraction(1, 3) if grid[t // size][t % size] == "G" else 0
            transitions[s][a], rewards[s][a] = law, reward
    return transitions, rewards


def greedy(transitions, rewards, gamma):
    """Per state the first action maximising Q*, from value iteration in floats."""
    states = range(len(transitions))
    g = float(gamma)
    q = {s: {a: 0.0 for a in range(4)} for s in states}
    v = {s: 0.0 for s in states}
    for _ in range(100000):
        q = {s: {a: float(rewards[s][a]) + g * sum(float(p) * v[t] for t, p in transitions[s][a].items())
                 for a in range(4)} for s in states}
        new = {s: max(q[s].values()) for s in states}
        change = max(abs(new[s] - v[s]) for s in states)
        v = new
        if change < 1e-13:
            break
    # Ties by action order; a difference within float rounding counts as a tie.
    return {s: next(a for a in range(4) if q[s][a] >= max(q[s].values()) - 1e-12) for s in states}


def write(path, h, epsilon=Fraction(1, 5), size=8, gamma=Fraction(99, 100)):
    """Writes the instance; returns its supported (s_t, chunk) pairs, size^2 * 4^h, if epsilon > 0 (else None)."""
    epsilon, gamma = Fraction(epsilon), Fraction(gamma)
    if not 0 <= epsilon <= 1:
        raise ValueError("epsilon must be in [0, 1]")
    transitions, rewards = model(size)
    best = greedy(transitions, rewards, gamma)
    n = size * size
    name = [str(s) for s in range(n)]
    policy = {name[s]: {ACTIONS[a]: str(epsilon / 4 + (1 - epsilon if a == best[s] else 0))
                        for a in range(4) if epsilon > 0 or a == best[s]} for s in range(n)}
    instance = {
        "format": "olc-mdp/1",
        "name": f"FrozenLake {size}x{size}, slippery, epsilon-greedy data (epsilon {epsilon})",
        "description": "Gymnasium's FrozenLake-v1 env.P (is_slippery=True), map " + "/".join(MAPS[size]) +
                       "; state row * size + col; holes and goal absorbing with reward 0, as ordinary states; "
                       "r(s, a) = P(entering G | s, a); data: epsilon-greedy on Q* from every state uniformly",
        "gamma": str(gamma),
        "h": h,
        "n": h,
        "states": name,
        "actions": ACTIONS,
        "transitions": {name[s]: {ACTIONS[a]: {name[t]: str(p) for t, p in sorted(law.items())}
                                  for a, law in row.items()} for s, row in transitions.items()},
        "rewards": {name[s]: {ACTIONS[a]: str(r) for a, r in row.items() if r} for s, row in rewards.items()
                    if any(row.values())},
        "data": {"components": [{"name": "epsilon-greedy", "weight": 1,
                                 "start": {name[s]: str(Fraction(1, n)) for s in range(n)}, "policy": policy}]},
    }
    with open(path, "w") as f:
        json.dump(instance, f, separators=(",", ":"))
    return n * 4 ** h if epsilon > 0 else None  # greedy alone: its chunks depend on where the slips go


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", help="the olc-mdp/1 JSON file to write")
    parser.add_argument("--h", type=int, required=True, help="chunk length h (= n)")
    parser.add_argument("--epsilon", default="1/5", help="exploration, exact (default 1/5)")
    parser.add_argument("--size", type=int, choices=sorted(MAPS), default=8, help="map size (default 8)")
    parser.add_argument("--gamma", default="99/100", help="discount, exact (default 99/100)")
    args = parser.parse_args()
    if args.h < 1:
        sys.exit("frozenlake.py: --h must be >= 1")
    try:
        pairs = write(args.out, args.h, Fraction(args.epsilon), args.size, Fraction(args.gamma))
    except (ValueError, ZeroDivisionError) as e:
        sys.exit(f"frozenlake.py: {e}")
    print(f"{args.out}: {args.size * args.size} states, h = n = {args.h}, "
          f"{pairs if pairs else 'some'} supported (s_t, chunk) pairs")


if __name__ == "__main__":
    main()
