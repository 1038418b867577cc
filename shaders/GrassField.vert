// Stage: vertex, osgShaderFX::GrassField: a tile's grass objects, 8 vertices each.
// Inputs: sfx_Vertex = (offset across the quad -0.5..0.5, quad 0 or 1, height fraction 0 or 1) of the
// template, gl_VertexID (8 per object). Uniforms: sfx_grassObjects (RGBA32UI texel i: the root's float
// bits; the shape word), sfx_grassShape (width min, width step, height min, height step: decodes the
// word), sfx_grassFirstObject (per tile), sfx_grassWind (direction xy, strength), sfx_grassWaves[]
// (amplitude, 2 pi / wavelength, phase wrapped on the CPU), sfx_grassFade (start, end). Outputs:
// sfx_blade (texture coordinate, sway at this height, brightness), fade (fading without thinning).
// With SFX_GRASS_OBSTACLES (how many, 1..16) and SFX_GRASS_TRAIL (samples of each one's path):
// sfx_grassObstacles[] ((start, radius), (end, 0) per obstacle), sfx_grassTrails[] ((centre, weight) per
// sample, newest first), sfx_grassObstacleReach[] (a sphere holding each one's reach): the blades bend away
// from them (GrassField.h, Obstacle).
// SFX_GRASS_DEBUG_PROBE (tests only, never set by the library): N points per object drawn at pixels.
#pragma import_defines(SFX_GRASS_WIND, SFX_GRASS_WAVES, SFX_GRASS_SINE, SFX_GRASS_TAYLOR_ORDER, SFX_GRASS_FADE, SFX_GRASS_THINNING, SFX_GRASS_DEBUG_PROBE, SFX_GRASS_OBSTACLES, SFX_GRASS_TRAIL, SFX_GRASS_NEAR, SFX_GRASS_LOD)

#ifndef SFX_GRASS_WAVES
#define SFX_GRASS_WAVES 1
#endif
#ifndef SFX_GRASS_SINE
#define SFX_GRASS_SINE 2
#endif
#ifndef SFX_GRASS_TAYLOR_ORDER
#define SFX_GRASS_TAYLOR_ORDER 7
#endif

uniform usamplerBuffer sfx_grassObjects;
uniform vec4 sfx_grassShape;
uniform int sfx_grassFirstObject;
#ifdef SFX_GRASS_LOD
uniform float sfx_grassWiden; // a far level's blades: 1 / the fraction of them it draws
#endif
#ifdef SFX_GRASS_WIND
uniform vec3 sfx_grassWind;
uniform vec4 sfx_grassWaves[SFX_GRASS_WAVES];
#endif
#ifdef SFX_GRASS_FADE
uniform vec2 sfx_grassFade;
#endif
// The obstacles' work only in tiles one of them reaches (SFX_GRASS_NEAR, set per tile at each update), and in
// the tests' probe.
#if defined(SFX_GRASS_OBSTACLES) && !defined(SFX_GRASS_NEAR) && !defined(SFX_GRASS_DEBUG_PROBE)
#undef SFX_GRASS_OBSTACLES
#endif
#ifdef SFX_GRASS_OBSTACLES
uniform vec4 sfx_grassObstacles[2 * SFX_GRASS_OBSTACLES];
uniform vec4 sfx_grassTrails[SFX_GRASS_OBSTACLES * SFX_GRASS_TRAIL];
uniform vec4 sfx_grassObstacleReach[SFX_GRASS_OBSTACLES]; // a sphere beyond which obstacle k and its path push nothing
#endif
#ifdef SFX_GRASS_DEBUG_PROBE
uniform ivec2 sfx_debugSize;
out vec4 sfx_debugProbe;
#endif

// One vector for all the blade's varyings: in llvmpipe each output vector costs the vertex and setup
// stages more than its components do (at 1M objects three outputs cost about a tenth of a static
// mesh's frame more than one).
out vec4 sfx_blade;
#if defined(SFX_GRASS_FADE) && !defined(SFX_GRASS_THINNING)
flat out float sfx_fade;
#endif

const float sfx_PI = 3.14159265358979;
const float sfx_TWO_PI = 6.28318530717959;

// x wrapped to [-pi, pi).
float sfx_grassWrap(float x)
{
    return x - sfx_TWO_PI * floor(x * (1.0 / sfx_TWO_PI) + 0.5);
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

// An object's tint in [0, 1) from its index, Fibonacci hashing (GrassField.cpp's objectTint): the
// top 24 bits of index * 2^32 / golden ratio, converted as a signed int (cheaper than from uint).
float sfx_grassTint(int id)
{
    return float(int((uint(id) * 0x9E3779B1u) >> 8)) * (1.0 / 16777216.0);
}

#ifdef SFX_GRASS_OBSTACLES
// The parameter of the point of segment [a, b] nearest p (0 where the segment is a point).
float sfx_grassNearest(vec3 p, vec3 a, vec3 b)
{
    vec3 ab = b - a;
    float l2 = dot(ab, ab);
    return l2 > 1e-12 ? clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
}

// The push on a blade of height h whose middle is m from point q of an obstacle of radius r at weight w,
// kept in `best` (away.xy, push) when it is stronger.
void sfx_grassPushBy(vec3 m, vec3 q, float r, float h, float w, inout vec3 best)
{
    vec3 d = m - q;
    float push = w * (1.0 - smoothstep(r, r + h, length(d)));
    if (push > best.z)
    {
        float l2 = dot(d.xy, d.xy);
        best = vec3(l2 > 1e-12 ? d.xy * inversesqrt(l2) : vec2(1.0, 0.0), push);
    }
}

// The strongest push on the blade: each obstacle where it is, then along its centre's path from where it
// is now, the weight interpolated along each stretch.
vec3 sfx_grassPush(vec3 m, float h)
{
    vec3 best = vec3(1.0, 0.0, 0.0);
    for (int k = 0; k < SFX_GRASS_OBSTACLES; ++k)
    {
        // Beyond this sphere neither the obstacle nor its path pushes (on a GPU the work is skipped).
        vec4 reach = sfx_grassObstacleReach[k];
        vec3 toReach = m - reach.xyz;
        if (dot(toReach, toReach) > reach.w * reach.w) continue;
        vec4 a = sfx_grassObstacles[2 * k], b = sfx_grassObstacles[2 * k + 1];
        sfx_grassPushBy(m, mix(a.xyz, b.xyz, sfx_grassNearest(m, a.xyz, b.xyz)), a.w, h, 1.0, best);
        vec4 from = vec4(0.5 * (a.xyz + b.xyz), 1.0);
        for (int j = 0; j < SFX_GRASS_TRAIL; ++j)
        {
            vec4 to = sfx_grassTrails[k * SFX_GRASS_TRAIL + j];
            vec4 q = mix(from, to, sfx_grassNearest(m, from.xyz, to.xyz));
            sfx_grassPushBy(m, q.xyz, a.w, h, q.w, best);
            from = to;
        }
    }
    return best;
}
#endif

void main()
{
#ifdef SFX_GRASS_DEBUG_PROBE
    int id = sfx_grassFirstObject + gl_VertexID / SFX_GRASS_DEBUG_PROBE; // the probe's points per object
#else
    int id = sfx_grassFirstObject + (gl_VertexID >> 3);
#endif
    // The root's three floats and the shape word: the rotation's cosine in 1022 steps of [-1, 1] (bits
    // 0-9), width and height in 2047 steps of their ranges (bits 10-20, 21-31); GrassField.cpp's
    // decodeShape. Converted from int: cheaper than from uint.
    uvec4 object = texelFetch(sfx_grassObjects, id);
    vec3 root = uintBitsToFloat(object.xyz);
    float cosine = float(int(object.w & 1023u)) * (2.0 / 1022.0) - 1.0;
    float width = sfx_grassShape.x + float(int((object.w >> 10) & 2047u)) * sfx_grassShape.y;
    float height = sfx_grassShape.z + float(int(object.w >> 21)) * sfx_grassShape.w;
#ifdef SFX_GRASS_LOD
    width *= sfx_grassWiden; // fewer blades, as much grass: their coverage kept
#endif

    float sway = 0.0;
    vec3 top = vec3(0.0, 0.0, height);
#ifdef SFX_GRASS_WIND
    // Only the top moves, on an arc: its distance to the root stays the height. Every vertex
    // evaluates it and the roots multiply it by 0 (a branch on the height costs more on a SIMD
    // vertex stage, where each vector holds roots and tops). The waves sum to the sway, the bend's
    // sine: the top moves sideways by sway * height and stays on the circle (no sin and cos of the
    // angle per vertex).
    vec2 direction = sfx_grassWind.xy;
    float along = dot(direction, root.xy);
    for (int k = 0; k < SFX_GRASS_WAVES; ++k)
        sway += sfx_grassWaves[k].x * sfx_grassSin(sfx_grassWrap(sfx_grassWaves[k].z - sfx_grassWaves[k].y * along));
    // Never past horizontal: the top stays above its root.
    sway = clamp(sway * sfx_grassWind.z, -0.985, 0.985);
    top = vec3(direction * sway, sqrt(1.0 - sway * sway)) * height;
#endif
#ifdef SFX_GRASS_OBSTACLES
    // The wind's bend plus the strongest push away from an obstacle, no longer than the clamp.
#ifdef SFX_GRASS_WIND
    vec2 bend = direction * sway;
#else
    vec2 bend = vec2(0.0);
#endif
    vec3 push = sfx_grassPush(root + vec3(0.0, 0.0, 0.5 * height), max(height, 1e-6));
    bend += push.xy * (0.985 * push.z);
    float bent = length(bend);
    if (bent > 0.985) bend *= 0.985 / bent;
    sway = min(bent, 0.985);
    top = vec3(bend, sqrt(max(0.0, 1.0 - dot(bend, bend)))) * height;
#endif
    // The rotation is in [0, pi): its sine is the cosine's complement. The second quad is the first
    // turned by 90 degrees: (c, s) -> (-s, c). No trigonometry per vertex.
    vec2 facing = vec2(cosine, sqrt(max(0.0, 1.0 - cosine * cosine)));
    vec2 axis = sfx_Vertex.y > 0.5 ? vec2(-facing.y, facing.x) : facing;
    vec3 across = vec3(axis, 0.0) * (sfx_Vertex.x * width);
    vec3 position = root + across + sfx_Vertex.z * top;

    float tint = sfx_grassTint(id);
    sfx_blade = vec4(sfx_Vertex.x + 0.5, sfx_Vertex.z, sfx_Vertex.z * abs(sway), 0.85 + 0.3 * tint);
#ifdef SFX_GRASS_FADE
    float distance = length((sfx_ModelViewMatrix * vec4(root, 1.0)).xyz);
    float fade = 1.0 - smoothstep(sfx_grassFade.x, sfx_grassFade.y, distance);
#ifdef SFX_GRASS_THINNING
    // Each object leaves at its own distance (its tint picks it): far grass thins out.
    bool dropped = tint >= fade;
#else
    sfx_fade = fade;
#endif
#endif
#ifdef SFX_GRASS_DEBUG_PROBE
    // Vertex i of the probe's geometry (template coordinates chosen by the test) at pixel i, carrying
    // its offset from the stored root and the blade's brightness.
    sfx_debugProbe = vec4(position - root, sfx_blade.w);
    vec2 pixel = vec2(gl_VertexID % sfx_debugSize.x, gl_VertexID / sfx_debugSize.x) + 0.5;
    gl_Position = vec4(pixel / vec2(sfx_debugSize) * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = 1.0;
#else
    gl_Position = sfx_ModelViewProjectionMatrix * vec4(position, 1.0);
#if defined(SFX_FOG) || defined(SFX_SHADOW) || defined(SFX_CLIP)
    vec3 eyePosition = (sfx_ModelViewMatrix * vec4(position, 1.0)).xyz;
#endif
#ifdef SFX_CLIP
    sfx_clip(vec4(eyePosition, 1.0));
#endif
#ifdef SFX_FOG
    sfx_fogCoord = sfx_fogCoordinateOf(eyePosition);
#endif
#ifdef SFX_SHADOW
    sfx_shadowCoordinates(eyePosition);
#endif
#if defined(SFX_GRASS_FADE) && defined(SFX_GRASS_THINNING)
    if (dropped) gl_Position = vec4(0.0, 0.0, 2.0, 1.0); // beyond the far plane: clipped whole
#endif
#endif
}
