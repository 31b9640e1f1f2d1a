# Tests of the lattice <-> structure mapping (src/mapping).
fv_add_test(test_mapping_conservation test_mapping_conservation.c map_sets.c LABELS mapping TIMEOUT 120)
fv_add_test(test_mapping_beam test_mapping_beam.c map_sets.c LABELS mapping TIMEOUT 120)
fv_add_test(test_mapping_errors test_mapping_errors.c map_sets.c LABELS mapping TIMEOUT 120)
fv_add_test(test_mapping_accuracy test_mapping_accuracy.c map_sets.c LABELS mapping TIMEOUT 300)
