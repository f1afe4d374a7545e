# sim tests
viscon_add_test(sim_model_world_test SOURCES model_world_test.cpp LIBS viscon::sim)
viscon_add_test(sim_velocity_policy_test SOURCES velocity_policy_test.cpp LIBS viscon::sim)
viscon_add_test(sim_adversary_test SOURCES adversary_test.cpp LIBS viscon::sim)
# Its own executable: it replaces the global operator new to count allocations.
viscon_add_test(sim_allocation_test SOURCES allocation_test.cpp
                ${PROJECT_SOURCE_DIR}/tests/common/counting_allocator.cpp LIBS viscon::sim)
