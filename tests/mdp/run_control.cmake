# The run control's memory limit: resident memory measured, growth stopped.
olc_test(mdp/test_run_control.cpp mdp)
