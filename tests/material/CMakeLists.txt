cdem_test(test_material_elastic test_elastic.cpp)
cdem_test(test_material_principal test_principal.cpp)
cdem_test(test_material_mohr_coulomb test_mohr_coulomb.cpp)

# Timing of the kernels (ns per call), not a test: build with --target mc_timing, run by hand.
add_executable(mc_timing mc_timing.cpp)
target_link_libraries(mc_timing PRIVATE cdem)
cdem_test(test_material_dynamic_increase test_dynamic_increase.cpp)
