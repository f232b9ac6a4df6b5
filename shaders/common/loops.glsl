// The uniforms the `uniform` loop form reads (techniques/loop_defines.hpp defines the names).
#ifdef LOOP_UNIFORM_LINEAR
uniform int LOOP_UNIFORM_LINEAR;
#endif
#ifdef LOOP_UNIFORM_BINARY
uniform int LOOP_UNIFORM_BINARY;
#endif
#ifdef LOOP_UNIFORM_SHADOW
uniform int LOOP_UNIFORM_SHADOW;
#endif
