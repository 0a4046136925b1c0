olc_test(constructions/test_thm_ddyn_con.cpp thm:ddyn-con)
