cdem_test(test_solver test_wave.cpp test_energy.cpp test_interface.cpp test_crushed.cpp test_contact.cpp test_symmetry.cpp
          test_vector_kernels.cpp test_spring_gather.cpp test_erosion_bound.cpp test_ownership.cpp
          test_balance.cpp)
cdem_test(test_solver_tools test_tools.cpp)
