fv_add_test(test_case_json test_case_json.c LABELS io TIMEOUT 60)
