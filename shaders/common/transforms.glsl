// The camera and object transforms (rigid: the model matrix has no scale, so mat3(u_model)
// transforms normals too).
uniform mat4 u_model;
uniform mat4 u_view_proj;
