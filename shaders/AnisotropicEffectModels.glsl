// Stage: fragment, osgShaderFX::AnisotropicEffect (after AnisotropicEffect.glsl, before AnisotropicEffect.frag).
// The lighting models other than the strands', one compiled in by its define (SFX_ANISO_HAIR, SFX_ANISO_GGX,
// SFX_ANISO_WARD). Each is evaluated per fragment, per light, in an orthonormal frame (n, t, b = n x t) with l
// towards the light and v towards the eye, and gives two terms: `diffuse` (multiplies k_d and the light's
// diffuse colour) and `specular` (multiplies the light's specular colour). Radiance is pi f E (n.l): a light's
// colour is the irradiance under which a white Lambertian surface facing it shows that colour.
// Uniforms: sfx_hair (primary shift, secondary shift, secondary exponent, noise), sfx_hairTint; sfx_ggx
// (metallic, roughness, strength, dielectric F0), sfx_ggxRotation (cos, sin); sfx_ward (alpha_x, alpha_y).
// Guards: roughness^2 at least 1e-3 (GGX), n.v at least 1e-3 (GGX, Ward: grazing views), a divisor (n.h)^2
// at least 1e-12 and no highlight for n.h <= 1e-6 (Ward), degenerate tangents replaced by a direction across n.

#ifdef SFX_ANISO_SURFACE_MODEL
const float sfx_pi = 3.14159265358979;
const float sfx_minNV = 1e-3;

// An orthonormal frame from the fragment's normal and tangent: t made perpendicular to n; where it is (nearly)
// along n, any direction across n.
void sfx_anisoFrame(vec3 n, vec3 tangent, out vec3 t, out vec3 b)
{
    vec3 across = tangent - n * dot(n, tangent);
    if (dot(across, across) < 1e-8)
        across = cross(n, abs(n.x) < 0.57735 ? vec3(1.0, 0.0, 0.0) : (abs(n.y) < 0.57735 ? vec3(0.0, 1.0, 0.0) : vec3(0.0, 0.0, 1.0)));
    t = normalize(across);
    b = cross(n, t);
}
#endif

#ifdef SFX_ANISO_HAIR
uniform vec4 sfx_hair;
uniform vec4 sfx_hairTint;

// One shifted lobe (Scheuermann): the tangent tilted by `shift` along the normal, sin(t', h)^e, faded out
// where t'.h goes from 0 to -1 (the half vector pointing towards the root).
float sfx_hairLobe(vec3 t, vec3 n, float shift, vec3 h, float e)
{
    vec3 shifted = normalize(t + shift * n);
    float th = clamp(dot(shifted, h), -1.0, 1.0);
    return smoothstep(-1.0, 0.0, th) * sfx_safePow(sfx_safeSqrt(1.0 - th * th), e);
}

// Kajiya-Kay diffuse sin(t, l) and the two lobes: k_s's at the primary shift and exponent, the tint's at the
// secondary ones, masked by `mask` (the shift map's noise).
void sfx_hairTerms(vec3 n, vec3 t, vec3 l, vec3 v, vec3 ks, float exponent, float shiftOffset, float mask,
                   out vec3 diffuse, out vec3 specular)
{
    float tl = clamp(dot(t, l), -1.0, 1.0);
    diffuse = vec3(sfx_safeSqrt(1.0 - tl * tl));
    vec3 h = sfx_safeNormalize(l + v);
    specular = ks * sfx_hairLobe(t, n, sfx_hair.x + shiftOffset, h, exponent) +
               sfx_hairTint.rgb * (mask * sfx_hairLobe(t, n, sfx_hair.y + shiftOffset, h, sfx_hair.z));
}
#endif

#ifdef SFX_ANISO_GGX
uniform vec4 sfx_ggx;
uniform vec2 sfx_ggxRotation;

// The anisotropy direction (glTF: the texture's or (1, 0), rotated) as a tangent-plane unit vector and the
// strength, made non-negative: a negative strength stretches across the direction, as a quarter turn does.
void sfx_ggxDirection(vec3 direction, out vec2 dir, out float strength)
{
    vec2 d = direction.xy;
    d = vec2(sfx_ggxRotation.x * d.x - sfx_ggxRotation.y * d.y, sfx_ggxRotation.y * d.x + sfx_ggxRotation.x * d.y);
    strength = sfx_ggx.z * direction.z;
    if (strength < 0.0)
    {
        d = vec2(-d.y, d.x);
        strength = -strength;
    }
    dir = dot(d, d) > 1e-12 ? normalize(d) : vec2(1.0, 0.0);
}

// Metallic-roughness GGX with glTF's anisotropy along t (the direction) at `strength` (0..1): D_aniso, height-correlated Smith visibility, Schlick's
// Fresnel from F0 = mix(dielectric F0, base, metallic); diffuse (1 - F)(1 - metallic)(n.l).
void sfx_ggxTerms(vec3 n, vec3 t, vec3 b, vec3 l, vec3 v, float strength, vec3 base, out vec3 diffuse,
                  out vec3 specular)
{
    diffuse = vec3(0.0);
    specular = vec3(0.0);
    float nl = dot(n, l);
    if (nl <= 0.0) return;
    float nv = max(dot(n, v), sfx_minNV);
    float metallic = sfx_ggx.x;
    float alpha = max(sfx_ggx.y * sfx_ggx.y, 1e-3);
    float at = mix(alpha, 1.0, strength * strength), ab = alpha;
    vec3 h = sfx_safeNormalize(l + v);
    float nh = dot(n, h), th = dot(t, h), bh = dot(b, h);
    float a2 = at * ab;
    vec3 f = vec3(ab * th, at * bh, a2 * nh);
    float w2 = a2 / max(dot(f, f), 1e-30);
    float d = a2 * w2 * w2 / sfx_pi;
    float lambdaV = nl * length(vec3(at * dot(t, v), ab * dot(b, v), nv));
    float lambdaL = nv * length(vec3(at * dot(t, l), ab * dot(b, l), nl));
    float vis = 0.5 / max(lambdaV + lambdaL, 1e-30);
    vec3 f0 = mix(vec3(sfx_ggx.w), base, metallic);
    float vh = clamp(dot(v, h), 0.0, 1.0);
    vec3 fresnel = f0 + (1.0 - f0) * sfx_safePow(1.0 - vh, 5.0);
    specular = sfx_pi * fresnel * (d * vis * nl);
    diffuse = (1.0 - fresnel) * ((1.0 - metallic) * nl);
}
#endif

#ifdef SFX_ANISO_WARD
uniform vec2 sfx_ward;

// Ward (1992): rho_d / pi + rho_s exp(-((h.t / ax)^2 + (h.b / ay)^2) / (h.n)^2) / (4 pi ax ay sqrt((n.l)(n.v))).
void sfx_wardTerms(vec3 n, vec3 t, vec3 b, vec3 l, vec3 v, vec3 ks, out vec3 diffuse, out vec3 specular)
{
    diffuse = vec3(0.0);
    specular = vec3(0.0);
    float nl = dot(n, l);
    if (nl <= 0.0) return;
    float nv = max(dot(n, v), sfx_minNV);
    vec3 h = sfx_safeNormalize(l + v);
    float x = dot(h, t) / sfx_ward.x, y = dot(h, b) / sfx_ward.y, z = dot(h, n);
    // h below the surface (v nearly -l, only past a silhouette's interpolated normal): no highlight.
    float e = z > 1e-6 ? exp(-(x * x + y * y) / max(z * z, 1e-12)) : 0.0;
    specular = ks * (e * sqrt(nl / nv) / (4.0 * sfx_ward.x * sfx_ward.y));
    diffuse = vec3(nl);
}
#endif
