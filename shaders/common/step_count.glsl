// Step counting (--count-steps). Built with COUNT_STEPS, a march program writes per pixel how
// many of its steps did work: the iterations a scalar march, exiting as soon as it could, would
// have run. R = linear (or cone) steps of the view ray, G = binary-search steps, B = shadow
// steps, A = 1 on covered pixels; into a float target, once, after the timed frames. The timed
// programs are built without it, so counting costs them nothing.
#ifdef COUNT_STEPS
int steps_linear = 0;
int steps_binary = 0;
int steps_shadow = 0;
#define COUNT_STEP(counter) ++counter
#define COUNT_STEPS_ADD(counter, n) counter += (n)
vec4 countedOr(vec4 color) { return vec4(float(steps_linear), float(steps_binary), float(steps_shadow), 1.0); }
#else
#define COUNT_STEP(counter)
#define COUNT_STEPS_ADD(counter, n)
vec4 countedOr(vec4 color) { return color; }
#endif
