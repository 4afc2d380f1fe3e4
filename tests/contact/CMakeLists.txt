cdem_test(test_contact_surface test_ogive_distance.cpp test_rigid_ogive.cpp
           test_candidate_list.cpp)
cdem_test(test_block_contact test_block_contact.cpp)
cdem_test(test_cracked_column test_cracked_column.cpp)
