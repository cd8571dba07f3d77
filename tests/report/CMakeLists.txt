# The report and the trade-off sweep: both write output trees, and run the commands.
shadelab_add_gtest(report_tests LABEL integration SOURCES tradeoff_test.cpp report_test.cpp LIBS shadelab::report)
