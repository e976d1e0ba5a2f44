#version 450
// Eye adaptation: the log-average luminance of the final HDR frame (after Tyndall's composite)
// sets a target exposure (a mid-grey key); the adapted exposure moves toward it exponentially,
// exposure += (target - exposure) * (1 - exp(-dt * rate)), so a walk from the shade into the
// sunset's shafts adapts over about a second, as the eye does.
layout(local_size_x = 256) in;
layout(set = 0, binding = 0) uniform sampler2D hdr;
layout(std430, set = 0, binding = 1) buffer State { float exposure; float logAverage; } state;
layout(push_constant) uniform Push { float dt; float rate; float key; uint reset; } push;
shared float partial[256];
void main() {
    ivec2 size = textureSize(hdr, 0);
    uint count = uint(size.x * size.y);
    float sum = 0.0;
    for (uint i = gl_LocalInvocationIndex; i < count; i += 256u) {
        vec3 c = texelFetch(hdr, ivec2(int(i) % size.x, int(i) / size.x), 0).rgb;
        float lum = dot(c, vec3(0.2126, 0.7152, 0.0722));
        sum += log(max(lum, 1e-4));
    }
    partial[gl_LocalInvocationIndex] = sum;
    barrier();
    for (uint s = 128u; s > 0u; s >>= 1) {
        if (gl_LocalInvocationIndex < s)
            partial[gl_LocalInvocationIndex] += partial[gl_LocalInvocationIndex + s];
        barrier();
    }
    if (gl_LocalInvocationIndex == 0u) {
        float logAverage = partial[0] / float(count);
        float target = push.key / exp(logAverage);
        float previous = state.exposure;
        if (push.reset != 0u || !(previous > 0.0)) previous = target;
        state.exposure = previous + (target - previous) * (1.0 - exp(-push.dt * push.rate));
        state.logAverage = logAverage;
    }
}
