# The committed texts generated from the gains' table smc_params.def
# (make params writes them; CTest params_generated checks them).
add_executable(smc_params_gen smc_params_gen.c)
target_link_libraries(smc_params_gen PRIVATE smc_core)
add_test(NAME params_generated COMMAND smc_params_gen check ${CMAKE_SOURCE_DIR})
