# Coupling loop: accelerators on synthetic maps, the loop with a stub
# structure, and (with the solver and the beam) the AE-249 checks.
fv_add_test(test_coupling_accel test_accel.c LABELS coupling TIMEOUT 60)
