olc_test(test_lemmas properties/test_lemmas.cpp lemma:mvp-cp lemma:ttvbf lemma:tvc lemma:dpi-fdiv lemma:opt-comp lemma:ns lemma:ss-bound lemma:opt-mono)
