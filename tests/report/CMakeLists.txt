shadelab_add_gtest(report_tests SOURCES tradeoff_test.cpp report_test.cpp LIBS shadelab::report)
add_dependencies(report_tests shadelab)
