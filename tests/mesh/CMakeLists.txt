fv_add_test(test_mesher test_mesher.c LABELS mesh TIMEOUT 60)
