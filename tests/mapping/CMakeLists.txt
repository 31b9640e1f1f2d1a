# Tests of the lattice <-> structure mapping (src/mapping).
fv_add_test(test_mapping_conservation test_mapping_conservation.c map_sets.c LABELS mapping TIMEOUT 120)
