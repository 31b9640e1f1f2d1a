# Unit tests of the numerical core (kernel, solver cache, loads).
set(FV_CORE_INTERNAL ${PROJECT_SOURCE_DIR}/src/core)
fv_add_test(core_kernel test_kernel.c LIBS fv_wing_cases)
target_include_directories(core_kernel PRIVATE ${FV_CORE_INTERNAL})
fv_add_test(core_solver_cache test_solver_cache.c LIBS fv_wing_cases)
fv_add_test(core_loads test_loads.c LIBS fv_wing_cases)
