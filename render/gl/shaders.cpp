// GLSL sources. Everything is deterministic: no time, no noise, no derivatives
// in non-uniform control flow.
#include "shaders.h"

namespace gamecam::render::detail::shaders {

// The framebuffer is plain RGBA8 holding sRGB-encoded values (an sRGB framebuffer's encode on
// every written pixel was a fifth of llvmpipe's work on the tour): the shaders encode, and
// where a colour is a per-vertex value they encode it per vertex, so those fragment shaders do
// no more than before (encoding every pixel instead, with the cheap curve below, cost the
// tour's 720p frame 11 M instructions more under callgrind: 234 against 224 M). The sRGB
// curve, exact (IEC 61966-2-1), for linear values >= 0; values above 1 follow the curve on
// (the framebuffer clamps). Pasted into the vertex shaders that use it.
#define GAMECAM_SRGB_ENCODE_GLSL                                                        \
  "vec3 srgbEncode(vec3 linear) {\n"                                                    \
  "  vec3 v = max(linear, vec3(0.0));\n"                                                \
  "  return mix(1.055 * pow(max(v, vec3(1e-6)), vec3(1.0 / 2.4)) - 0.055, 12.92 * v,\n" \
  "             lessThanEqual(v, vec3(0.0031308)));\n"                                  \
  "}\n"

// The same curve for a fragment shader, cheap: three square roots and a multiply-add per
// channel above the linear toe (Ian Taylor's fit, popularised by chilliant.com), within 0.4 of
// an 8-bit level of the exact curve over [0, 1], so at most one level off once rounded.
#define GAMECAM_SRGB_ENCODE_FAST_GLSL                                                 \
  "vec3 srgbEncodeFast(vec3 linear) {\n"                                              \
  "  vec3 v = clamp(linear, 0.0, 1.0);\n"                                             \
  "  vec3 s1 = sqrt(v), s2 = sqrt(s1), s3 = sqrt(s2);\n"                              \
  "  return mix(0.585122381 * s1 + 0.783140355 * s2 - 0.368262736 * s3, 12.92 * v,\n" \
  "             lessThan(v, vec3(0.0031308)));\n"                                     \
  "}\n"

// Compiled with a "#version 330 core" line and #defines for the variant:
// TEXTURE (sample uTexture at vUv), GRID (world-space grid lines), VERTEX_COLOR
// (attribute 3 multiplies the colour: the level's material colours, debug boxes), MODEL
// (uModel places the mesh; without it positions are world space already, as the
// level's are), DEPTH_ONLY (positions only, no colour: the level's depth pre-pass),
// ALPHA_TEST (with TEXTURE: a cut-out texture, alpha_cutout.h; texels below 0.5 alpha are
// holes, the rest opaque), PIXEL_ENCODE (the colour encoded per pixel: with TEXTURE, see below).
//
// Lighting (Lambert + ambient, two-sided) and fog are computed and folded into the
// colour per vertex, so the fragment shader, which llvmpipe runs for every covered
// pixel, is cheaper than a bare lit shader (only the grid costs more): level triangles are small,
// the ground is a ring mesh dense near the eye, and a directional light has no highlight that
// per-pixel lighting would place better. Without a texture the colour is sRGB-encoded per
// vertex too: the fragment shader's multiply-add (colour x grid + fog) works on encoded
// values and the grid's strengths are given for encoded values (see useSurface()). A texel is
// a value per pixel: textured variants (PIXEL_ENCODE) keep the colour linear, sample the sRGB
// texture decoded, and encode the pixel with srgbEncodeFast(), as the sRGB framebuffer did.
const char* const kSurfaceVertex = GAMECAM_SRGB_ENCODE_GLSL R"(
invariant gl_Position;  // the depth pre-pass and the shading pass must agree exactly
layout(location = 0) in vec3 aPosition;
uniform mat4 uViewProj;
#ifdef DEPTH_ONLY
void main() { gl_Position = uViewProj * vec4(aPosition, 1.0); }
#else
layout(location = 1) in vec3 aNormal;
#ifdef TEXTURE
layout(location = 2) in vec2 aUv;
out vec2 vUv;
#endif
#ifdef VERTEX_COLOR
layout(location = 3) in vec4 aColor;
#endif
#ifdef MODEL
uniform mat4 uModel;  // rotation, uniform scale, translation
#endif
#ifdef GRID
out vec2 vGrid;  // metres along the plane across the dominant normal axis
#endif
uniform vec3 uEye;
uniform vec3 uToSun;     // unit, towards the light
uniform vec3 uSunColor;
uniform vec3 uAmbient;
uniform vec2 uFog;       // start (m), 1 / (end - start) (0: no fog)
uniform vec3 uFogColor;  // linear
uniform vec4 uBaseColor;
uniform float uAlphaScale;
// The pixel's colour is vScale.rgb (times the texel and the grid) + vFogAdd. PIXEL_ENCODE:
// linear, the base colour lit and faded by the fog plus the fog's colour. Otherwise encoded:
// the lit base colour encoded, faded towards the encoded fog colour by a weight per channel
// chosen so that at the vertex the sum is exactly the encoding of the linear fogged colour
// (fog mixed in linear light, as before; the encoded weight differs from the fog factor).
out vec4 vScale;         // rgb: lit base x (1 - fog weight); a: base alpha x alpha scale
out vec3 vFogAdd;        // fog colour x fog weight
void main() {
#ifdef MODEL
  vec3 world = (uModel * vec4(aPosition, 1.0)).xyz;
  vec3 n = normalize(mat3(uModel) * aNormal);
#else
  vec3 world = aPosition;
  vec3 n = normalize(aNormal);
#endif
  vec3 toEye = uEye - world;
  n = dot(n, toEye) < 0.0 ? -n : n;  // two-sided, whatever the winding
  vec3 light = uAmbient + uSunColor * max(dot(n, uToSun), 0.0);
  float fog = clamp((length(toEye) - uFog.x) * uFog.y, 0.0, 1.0);
  vec4 base = uBaseColor;
#ifdef VERTEX_COLOR
  base *= aColor;
#endif
  vec3 lit = base.rgb * light;
#ifdef PIXEL_ENCODE
  vScale = vec4(lit * (1.0 - fog), base.a * uAlphaScale);
  vFogAdd = uFogColor * fog;
#else
  vec3 clear = srgbEncode(lit);                                    // no fog
  vec3 fogged = srgbEncode(mix(lit, uFogColor, fog));              // fog in linear light
  vec3 fogColor = srgbEncode(uFogColor);
  vec3 toFog = fogColor - clear;
  // clear + weight x toFog = fogged; where the surface has the fog's colour any weight does
  vec3 weight = mix(vec3(fog), clamp((fogged - clear) / toFog, 0.0, 1.0),
                    greaterThan(abs(toFog), vec3(1e-4)));
  vScale = vec4(clear * (1.0 - weight), base.a * uAlphaScale);
  vFogAdd = fogColor * weight;
#endif
#ifdef GRID
  vec3 a = abs(n);
  vGrid = (a.y >= a.x && a.y >= a.z) ? world.xz : (a.x >= a.z ? world.zy : world.xy);
#endif
#ifdef TEXTURE
  vUv = aUv;
#endif
  gl_Position = uViewProj * vec4(world, 1.0);
}
#endif
)";

const char* const kSurfaceFragment = GAMECAM_SRGB_ENCODE_FAST_GLSL R"(
#ifdef DEPTH_ONLY
void main() {}
#else
in vec4 vScale;
in vec3 vFogAdd;
#ifdef TEXTURE
in vec2 vUv;
uniform sampler2D uTexture;
#endif
out vec4 oColor;
#ifdef GRID
in vec2 vGrid;
uniform vec4 uGrid;         // 1 / minor spacing, 1 / major spacing, minor, major strength
uniform vec2 uGridSpacing;  // minor, major spacing (m): multiplied, no division per pixel

// How much the lines of the grid with unit spacing in `coord` darken this pixel:
// `strength` on a line, about one pixel wide (pixelsPerUnit per axis), fading out
// where lines crowd closer than a few pixels (density = units per pixel), so
// distant grids do not alias. The distance to the nearest line is |c - round(c)|.
float gridLine(vec2 coord, vec2 pixelsPerUnit, float density, float strength) {
  vec2 g = abs(coord - roundEven(coord)) * pixelsPerUnit;
  return clamp(1.0 - min(g.x, g.y), 0.0, 1.0) * clamp(strength * (2.0 - 4.0 * density), 0.0, strength);
}
#endif

void main() {
  vec4 c = vScale;
#ifdef ALPHA_TEST
  if (texture(uTexture, vUv).a < 0.5) discard;  // kAlphaCutoff: a hole of the cut-out
#endif
#ifdef TEXTURE
  c *= texture(uTexture, vUv);
#endif
#ifdef ALPHA_TEST
  c.a = vScale.a;  // what is left of a cut-out is opaque
#endif
#ifdef GRID
  vec2 w = max(fwidth(vGrid), vec2(1e-6));  // metres per pixel
  vec2 invW = 1.0 / w;                       // the one division per pixel
  float density = max(w.x, w.y);
  c.rgb *= 1.0 - max(gridLine(vGrid * uGrid.x, invW * uGridSpacing.x, density * uGrid.x, uGrid.z),
                     gridLine(vGrid * uGrid.y, invW * uGridSpacing.y, density * uGrid.y, uGrid.w));
#endif
#ifdef PIXEL_ENCODE
  oColor = vec4(srgbEncodeFast(c.rgb + vFogAdd), c.a);
#else
  oColor = vec4(c.rgb + vFogAdd, c.a);
#endif
}
#endif
)";

const char* const kSkyVertex = "#version 330 core\n" GAMECAM_SRGB_ENCODE_GLSL R"(
layout(location = 0) in vec3 aDirection;  // a unit direction of the sky dome, world space
uniform mat4 uViewProjRotation;           // projection * rotation part of the view
uniform vec3 uZenith;
uniform vec3 uHorizon;
uniform vec3 uNadir;
out vec3 vColor;
void main() {
  // The gradient per vertex, encoded (the dome's rings are dense near the horizon): the
  // fragment shader only interpolates, so the sky costs next to nothing.
  float up = clamp(aDirection.y, -1.0, 1.0);
  vColor = srgbEncode(up >= 0.0 ? mix(uHorizon, uZenith, sqrt(up)) : mix(uHorizon, uNadir, sqrt(-up)));
  vec4 p = uViewProjRotation * vec4(aDirection, 1.0);
  gl_Position = vec4(p.xy, p.w, p.w);  // on the far plane: only where nothing was drawn
}
)";

const char* const kSkyFragment = R"(#version 330 core
in vec3 vColor;
out vec4 oColor;
void main() { oColor = vec4(vColor, 1.0); }
)";

const char* const kLineVertex = "#version 330 core\n" GAMECAM_SRGB_ENCODE_GLSL R"(
layout(location = 0) in vec3 aPosition;
layout(location = 3) in vec4 aColor;  // linear RGBA
uniform mat4 uViewProj;
out vec4 vColor;                      // encoded RGB, alpha
void main() {
  vColor = vec4(srgbEncode(aColor.rgb), aColor.a);
  gl_Position = uViewProj * vec4(aPosition, 1.0);
}
)";

const char* const kLineGeometry = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
in vec4 vColor[];
out vec4 gColor;
uniform vec2 uViewportSize;  // pixels
uniform float uHalfWidth;    // pixels
void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  vec4 ca = vColor[0];
  vec4 cb = vColor[1];
  // Clip against the near plane (z = -w) before dividing by w.
  float da = a.z + a.w;
  float db = b.z + b.w;
  if (da < 0.0 && db < 0.0) return;
  if (da < 0.0) {
    float t = da / (da - db);
    a = mix(a, b, t);
    ca = mix(ca, cb, t);
  } else if (db < 0.0) {
    float t = db / (db - da);
    b = mix(b, a, t);
    cb = mix(cb, ca, t);
  }
  vec2 halfSize = 0.5 * uViewportSize;
  vec2 sa = a.xy / a.w * halfSize;
  vec2 sb = b.xy / b.w * halfSize;
  vec2 d = sb - sa;
  float len = length(d);
  vec2 dir = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  vec2 side = vec2(-dir.y, dir.x) * uHalfWidth / halfSize;
  vec2 cap = dir * uHalfWidth / halfSize;
  gColor = ca; gl_Position = vec4((a.xy / a.w - cap + side) * a.w, a.z, a.w); EmitVertex();
  gColor = ca; gl_Position = vec4((a.xy / a.w - cap - side) * a.w, a.z, a.w); EmitVertex();
  gColor = cb; gl_Position = vec4((b.xy / b.w + cap + side) * b.w, b.z, b.w); EmitVertex();
  gColor = cb; gl_Position = vec4((b.xy / b.w + cap - side) * b.w, b.z, b.w); EmitVertex();
  EndPrimitive();
}
)";

const char* const kLineFragment = R"(#version 330 core
in vec4 gColor;
uniform float uAlphaScale;
out vec4 oColor;
void main() { oColor = vec4(gColor.rgb, gColor.a * uAlphaScale); }
)";

const char* const kScreenVertex = R"(#version 330 core
layout(location = 0) in vec2 aPixel;
layout(location = 3) in vec4 aColor;
uniform vec2 uScreenSize;  // pixels
out vec4 vColor;
void main() {
  vColor = aColor;
  gl_Position = vec4(aPixel.x / uScreenSize.x * 2.0 - 1.0, 1.0 - aPixel.y / uScreenSize.y * 2.0,
                     0.0, 1.0);
}
)";

const char* const kScreenFragment = R"(#version 330 core
in vec4 vColor;
out vec4 oColor;
void main() { oColor = vColor; }
)";

}  // namespace gamecam::render::detail::shaders
