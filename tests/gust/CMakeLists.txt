# Gust loads (src/dynamics/gust_*.c): Sears, Kussner, the strip and doublet-
# lattice gust columns, the modal response in time and for turbulence.
fv_add_test(test_gust_sears test_gust_sears.c gust_wing.c LABELS gust TIMEOUT 60)
fv_add_test(test_gust_response test_gust_response.c gust_wing.c LABELS gust TIMEOUT 120)
fv_add_test(test_gust_dlm test_gust_dlm.c gust_wing.c LABELS gust TIMEOUT 300)
fv_add_test(test_gust_beam test_gust_beam.c LABELS gust TIMEOUT 60)
if(TARGET flexvlm_cli)
  fv_add_test(test_gust_cli test_gust_cli.c gust_example.c ../cli/clirun.c LIBS PkgConfig::CJSON LABELS gust TIMEOUT 300)
  add_dependencies(test_gust_cli flexvlm_cli)
endif()
if(TARGET flexvlm_cli)
  fv_add_test(bench_gust bench_gust.c gust_example.c ../cli/clirun.c LIBS PkgConfig::CJSON LABELS "gust;slow;bench" TIMEOUT 900)
  add_dependencies(bench_gust flexvlm_cli)
endif()
