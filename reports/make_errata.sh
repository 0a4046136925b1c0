#!/usr/bin/env bash
# Assembles reports/errata.md from the per-result entries in reports/errata/
# (one file per label, kept beside the suite that proves it), in the order
# the results appear in the paper. ctest checks that errata.md is current:
#   reports/make_errata.sh > reports/errata.md
set -euo pipefail
cd "$(dirname "$0")/errata"
order=(thm_bcvbias thm_bcvbiastight corollary_vb corollary_vbtight thm_lottery thm_suboptact thm_suboptactight
       thm_compare thm_suboptdqc thm_optvar thm_optvartight thm_ddyn_con prop_comparetight def_ss thm_ssf_bound
       lemma_mvp_cp lemma_ttvbf lemma_tvc lemma_dpi_fdiv lemma_opt_comp lemma_ns lemma_ss_bound lemma_opt_mono)
cat <<'HEAD'
# Errata of "Decoupled Q-Chunking" (theory sections)

Every place where the paper's construction, proof or statement, as written,
does not meet its own statement, with the passage (line numbers refer to the
LaTeX source of "Decoupled Q-Chunking"), the reading that works, and the test
that shows it. Results found **false as written** are stated with their
counterexample, kept as a test, and the test asserts the corrected statement.

This file is assembled from `reports/errata/<label>.md` by
`reports/make_errata.sh`; edit those.

## Summary

| result | status (details below) |
|---|---|
| thm:bcvbias | holds as stated; R_{t:t+h} sums one reward too many (upper index t+h-1) |
| thm:bcvbiastight | holds; the delta-branch must start at X0, and "flip the rewards" must flip Z's too |
| corollary:vb | holds when supp(P_D*(s_t)) is closed under D*'s segments; otherwise (found by olc_search) **false** when the state D* never starts from is completed with whole chunks, ill-posed when with single actions (no violation certain); a sign slip in the proof's last display |
| corollary:vbtight | holds; pi*(0 \| B_i) must be 1, not 1/2, for pi* to be optimal |
| thm:lottery | true, but the paper's MDP does not attain it (there V* > V*_ac); a corrected 7-state MDP does, exactly |
| thm:suboptact | holds (no violation found) when supp(P_D*(s_t)) is closed under D*'s segments, **false** otherwise (found by olc_search); D* must be optimal, as the proof uses |
| thm:suboptactight | the construction is inconsistent (a state never defined, a silent policy, D* not strongly OLC); the corrected reading attains the closed form on part of the range; **false near gamma = 1**, where the closed form exceeds 1/(1-gamma) |
| thm:compare | **false as written**: its stated hypotheses are not enough; holds with thm:suboptact's and a closed supp(P_D*(s_t)) |
| thm:suboptdqc | **false as written**, with pi-bullet defined along the whole path (a deterministic counterexample that leaves supp(P_D*(s_t)) but not the data); holds when execution stays in supp(P_D*(s_t)) |
| thm:optvar | **false as written**: the min(thL, thG) term comes from a reversed inequality, and the proof needs an unstated coverage of D*; (thL + thG)/((1-gamma)(1-gamma^h)) holds under that coverage and is tight there (a covered family tends to it) |
| thm:optvartight | holds after corrections on part of its range; false where bound - sigma > 1/(1-gamma); lemma:optvar-2's V* - V*_ac >= c/(1-gamma) is false |
| thm:ddyn-con | holds; the constant 3 can be 2 |
| prop:comparetight | true, but the proof's construction misses its own hypothesis; a corrected construction attains it on the whole range |
| def:ss | needs the discount gamma^h on V*(s_{t+h}) |
| thm:ssf-bound | holds on every instance tried (with def:ss discounted) |
| lemma:mvp-cp | true; the printed proof is not valid |
| lemma:ttvbf, lemma:tvc, lemma:opt-mono | hold as stated |
| lemma:dpi-fdiv, lemma:opt-comp, lemma:ns | hold; typos in the proofs |
| lemma:ss-bound | holds for the nominal value Vhat+_ac; the printed statement is about V+_ac (trivial) |
HEAD
for name in "${order[@]}"; do
  echo
  echo "<a id=\"$(echo "$name" | tr '_' '-')\"></a>"
  echo
  sed 's/^# /## /; s/^## \(.\)/### \1/; t; s/^### /#### /' "$name.md" | sed '1s/^### /## /'
done
# Entries not in the order above are still included, last. (No pipe into
# grep -q here: under pipefail, printf killed by SIGPIPE when grep stops at
# its match would fail the test and append an ordered entry twice.)
in_order() {
  local ordered
  for ordered in "${order[@]}"; do [ "$ordered" = "$1" ] && return 0; done
  return 1
}
for file in *.md; do
  name=${file%.md}
  in_order "$name" && continue
  echo
  sed 's/^# /## /' "$file"
done
