# rtgnav_compile_tests_at_o1()
#
# Called at the top of a package's tests: the targets the directory creates after it
# compile at -O1 in Release builds instead of -O3. What the tests run fast is the
# libraries' code, still at -O3; their own units are mostly GoogleTest's macros and checks,
# which at -O1 compile in a quarter to two fifths less time (test_dds.cpp 9.9 s at -O3,
# 7.4 s at -O1; test_parameters.cpp 7.7 s, 4.8 s).
macro(rtgnav_compile_tests_at_o1)
  add_compile_options($<$<CONFIG:Release>:-O1>)
endmacro()
