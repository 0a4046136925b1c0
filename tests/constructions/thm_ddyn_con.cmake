olc_test(test_thm_ddyn_con constructions/test_thm_ddyn_con.cpp thm:ddyn-con)
