# Shader tests: every tests/shaders/*.sl carries its expectations inside
# (see tests/tools/shadertest.c for the format).
"$BUILD"/tools/shadertest -I stdlib/include tests/shaders/*.sl
