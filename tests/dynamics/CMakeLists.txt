# Structural dynamics (src/dynamics, src/beam/modes.c): normal modes against
# closed forms, the mass model, the Goland wing.
fv_add_test(test_beam_modes test_beam_modes.c LABELS dynamics TIMEOUT 120)
fv_add_test(test_goland_modes test_goland_modes.c LABELS dynamics TIMEOUT 120)
fv_add_test(test_point_masses test_point_masses.c LABELS dynamics TIMEOUT 120)
fv_add_test(test_modes_track test_modes_track.c LABELS dynamics TIMEOUT 120)
fv_add_test(test_beam_modes_prestress test_beam_modes_prestress.c LABELS dynamics TIMEOUT 120)
