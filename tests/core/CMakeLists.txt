cdem_test(test_blend test_blend.cpp)
cdem_test(test_progress test_progress.cpp)
