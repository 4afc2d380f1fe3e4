target_sources(cdem PRIVATE projectile_contact.cpp block_contact.cpp overlap.cpp)
