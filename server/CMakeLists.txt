# flexvlm-server
