// Stage: vertex, osgShaderFX::GrassField: SFX_GRASS_BATCH grass objects per instance, 8 vertices each.
// Inputs: sfx_Vertex = (offset across the quad -0.5..0.5, quad 0 or 1, height fraction 0 or 1) of the
// template, gl_VertexID (8 per object), gl_InstanceID. Uniforms: sfx_grassObjects (texel 2 i: root.xyz,
// cos(rotation); 2 i + 1: width, height, tint, sin(rotation)), sfx_grassTile (per tile: first object, count),
// sfx_grassWind (direction xy, strength), sfx_grassWaves[] (amplitude, 2 pi / wavelength, phase wrapped
// on the CPU), sfx_grassFade (start, end). Outputs: texture coordinate, sway, brightness, fade (with fading, not thinning).
#pragma import_defines(SFX_GRASS_BATCH, SFX_GRASS_WIND, SFX_GRASS_WAVES, SFX_GRASS_SINE, SFX_GRASS_TAYLOR_ORDER, SFX_GRASS_FADE, SFX_GRASS_THINNING, SFX_GRASS_PROBE)

#ifndef SFX_GRASS_BATCH
#define SFX_GRASS_BATCH 32
#endif
#ifndef SFX_GRASS_WAVES
#define SFX_GRASS_WAVES 1
#endif
#ifndef SFX_GRASS_SINE
#define SFX_GRASS_SINE 2
#endif
#ifndef SFX_GRASS_TAYLOR_ORDER
#define SFX_GRASS_TAYLOR_ORDER 7
#endif

uniform samplerBuffer sfx_grassObjects;
uniform ivec2 sfx_grassTile;
#ifdef SFX_GRASS_WIND
uniform vec3 sfx_grassWind;
uniform vec4 sfx_grassWaves[SFX_GRASS_WAVES];
#endif
#ifdef SFX_GRASS_FADE
uniform vec2 sfx_grassFade;
#endif
#ifdef SFX_GRASS_PROBE
uniform int sfx_probeWidth;
uniform int sfx_probeHeight;
out vec4 sfx_probe;
#endif

out vec2 sfx_texCoord;
out float sfx_sway;
flat out float sfx_brightness;
#if defined(SFX_GRASS_FADE) && !defined(SFX_GRASS_THINNING)
flat out float sfx_fade;
#endif

const float sfx_PI = 3.14159265358979;
const float sfx_TWO_PI = 6.28318530717959;

// x wrapped to [-pi, pi).
float sfx_grassWrap(float x)
{
    return x - sfx_TWO_PI * floor((x + sfx_PI) / sfx_TWO_PI);
}

// sin(x) for x in [-pi, pi), by the chosen method.
float sfx_grassSin(float x)
{
#if SFX_GRASS_SINE == 0
    return sin(x);
#elif SFX_GRASS_SINE == 1
    // The thesis: x - x^3/3! + x^5/5! - ..., up to the given odd order.
    float x2 = x * x, term = x, sum = x;
    for (int n = 3; n <= SFX_GRASS_TAYLOR_ORDER; n += 2)
    {
        term *= -x2 / float((n - 1) * n);
        sum += term;
    }
    return sum;
#else
    // Zero at +-pi, so continuous across the wrap; least-squares fit, error 4.0e-4.
    float x2 = x * x;
    return x * (9.86960440108936 - x2) * (0.101253748130879 + x2 * (-0.00653072690477553 + x2 * 0.000145281186131652));
#endif
}

void main()
{
#ifdef SFX_GRASS_PROBE
    int local = gl_InstanceID; // one object per instance: its root and top vertex
#else
    int local = gl_InstanceID * SFX_GRASS_BATCH + gl_VertexID / 8;
#endif
    // The tile's last batch may be short: its missing objects are clipped below.
    bool missing = local >= sfx_grassTile.y;
    int id = sfx_grassTile.x + min(local, sfx_grassTile.y - 1);
    vec4 rootRotation = texelFetch(sfx_grassObjects, 2 * id);
    vec4 size = texelFetch(sfx_grassObjects, 2 * id + 1);
    vec3 root = rootRotation.xyz;

    float sway = 0.0;
    vec3 top = vec3(0.0, 0.0, size.y);
#ifdef SFX_GRASS_WIND
    // Only the top moves, on an arc: its distance to the root stays the height. Every vertex
    // evaluates it and the roots multiply it by 0 (a branch on the height costs more on a SIMD
    // vertex stage, where each vector holds roots and tops).
    // The waves sum to the sway, the bend's sine: the top moves sideways by sway * height and
    // stays on the circle (no sin and cos of the angle per vertex).
    vec2 direction = sfx_grassWind.xy;
    float along = dot(direction, root.xy);
    for (int k = 0; k < SFX_GRASS_WAVES; ++k)
        sway += sfx_grassWaves[k].x * sfx_grassSin(sfx_grassWrap(sfx_grassWaves[k].z - sfx_grassWaves[k].y * along));
    // Never past horizontal: the top stays above its root.
    sway = clamp(sway * sfx_grassWind.z, -0.985, 0.985);
    top = vec3(direction * sway, sqrt(1.0 - sway * sway)) * size.y;
#endif
    // The second quad is the first turned by 90 degrees: (c, s) -> (-s, c). No trigonometry per vertex.
    vec2 facing = vec2(rootRotation.w, size.w);
    vec2 axis = sfx_Vertex.y > 0.5 ? vec2(-facing.y, facing.x) : facing;
    vec3 across = vec3(axis, 0.0) * (sfx_Vertex.x * size.x);
    vec3 position = root + across + sfx_Vertex.z * top;

    sfx_texCoord = vec2(sfx_Vertex.x + 0.5, sfx_Vertex.z);
    sfx_sway = sfx_Vertex.z * abs(sway);
    sfx_brightness = 0.85 + 0.3 * size.z; // the object's random tint
#ifdef SFX_GRASS_FADE
    float distance = length((sfx_ModelViewMatrix * vec4(root, 1.0)).xyz);
    float fade = 1.0 - smoothstep(sfx_grassFade.x, sfx_grassFade.y, distance);
#ifdef SFX_GRASS_THINNING
    // Each object leaves at its own distance (its random tint picks it): far grass thins out.
    missing = missing || size.z >= fade;
#else
    sfx_fade = fade;
#endif
#endif
#ifdef SFX_GRASS_PROBE
    // Two points per object, its root vertex and its top vertex (the probe geometry's
    // vertices 0 and 1), at pixels 2 id and 2 id + 1, carrying their offset from the stored root.
    sfx_probe = vec4(position - root, 1.0);
    int index = 2 * id + gl_VertexID;
    vec2 pixel = vec2(index % sfx_probeWidth, index / sfx_probeWidth) + 0.5;
    gl_Position = vec4(pixel / vec2(sfx_probeWidth, sfx_probeHeight) * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = 1.0;
#else
    gl_Position = sfx_ModelViewProjectionMatrix * vec4(position, 1.0);
    if (missing) gl_Position = vec4(0.0, 0.0, 2.0, 1.0); // beyond the far plane: clipped whole
#endif
}
