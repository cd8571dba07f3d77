# The report and the trade-off sweep: both write output trees, and run the commands.
shadelab_add_gtest(report_tests LABEL integration SOURCES tradeoff_test.cpp report_test.cpp LIBS shadelab::report)
# The report folder's commit on the paths a file system rarely takes (its renames replaced).
shadelab_add_gtest(report_folder_tests LABEL unit SOURCES report_folder_test.cpp LIBS shadelab::report)
