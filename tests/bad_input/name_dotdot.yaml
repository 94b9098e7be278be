name: ../../escaped
