#pragma once
// The one way texbench code reaches GL: the loader glad generates at configure time. Its entry
// points are filled per process from the backend's get-proc-address (see Context).
#include <glad/gl.h>
