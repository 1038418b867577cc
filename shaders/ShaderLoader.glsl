// osgShaderFX prelude, every stage: written in by osgShaderFX::composeShaderSource()
// after the #version line and before the shader body.
// Inputs: none. Uniforms: none. Outputs: the sfx_ helper functions below.

// Normalize that never divides by zero: a zero vector stays (almost) zero.
vec3 sfx_safeNormalize(vec3 v)
{
    return v * inversesqrt(max(dot(v, v), 1e-12));
}

// Dot product of two unit vectors, clamped to the range rounding can leave.
float sfx_clampedDot(vec3 a, vec3 b)
{
    return clamp(dot(a, b), -1.0, 1.0);
}

float sfx_safeSqrt(float x)
{
    return sqrt(max(x, 0.0));
}

// x^e for x >= 0 (negative x counts as 0) and e >= 0, never NaN: 0^0 is 1,
// as std::pow has it, where GLSL's pow(0, 0) is undefined.
float sfx_safePow(float x, float e)
{
    return exp2(e * log2(max(x, 1e-37)));
}

// A fragment's colour combined with unit 0's texel as an osg::TexEnv in `mode` combines them (OpenGL 2.1,
// table 3.22): 2 REPLACE, 3 DECAL, 4 BLEND with `envColor` (the caller's gl_TextureEnvColor[0]: no built-in
// of the compatibility profile here, where every stage's prelude is), 5 ADD; any other MODULATE. Called with
// a constant mode: the branches fold.
vec4 sfx_texEnv(int mode, vec4 color, vec4 texel, vec3 envColor)
{
    if (mode == 2) return texel;
    if (mode == 3) return vec4(mix(color.rgb, texel.rgb, texel.a), color.a);
    if (mode == 4) return vec4(mix(color.rgb, envColor, texel.rgb), color.a * texel.a);
    if (mode == 5) return clamp(vec4(color.rgb + texel.rgb, color.a * texel.a), 0.0, 1.0);
    return color * texel;
}
