name: /tmp/tethersim_escaped
