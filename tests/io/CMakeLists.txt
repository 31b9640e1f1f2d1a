fv_add_test(test_case_json test_case_json.c LABELS io TIMEOUT 60)
fv_add_test(test_writers test_writers.c LABELS io TIMEOUT 60)
