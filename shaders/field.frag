#version 330 core
// Colours the CPU-splatted field texture (render/splat.h). Texel = (value, kind):
//   kind 1: a mapped value -> colours[floor(255 clamp((v - lo) / (hi - lo), 0, 1) + 0.5)]
//   kind 2: a palette slot -> colours[256 + int(v)]
//   kind 0: background     -> colours[256 + background_slot]
// The index rule is render::colormap_index(), so CPU reference colours are exact. One
// texture fetch per pixel and no branches: llvmpipe's cost here is per shaded pixel.
uniform sampler2D field;    // RG32F, one texel per frame pixel
uniform sampler2D colours;  // (256 + palette slots) x 1 RGBA8: colour table, then palette
uniform vec2 value_range;   // (lo, hi)
uniform int background_slot;
out vec4 colour;

void main() {
  vec2 texel = texelFetch(field, ivec2(gl_FragCoord.xy), 0).rg;
  float t = clamp((texel.r - value_range.x) / (value_range.y - value_range.x), 0.0, 1.0);
  int mapped = int(floor(t * 255.0 + 0.5));
  int kind = int(texel.g + 0.5);
  int slot = kind == 2 ? int(texel.r + 0.5) : background_slot;
  int index = kind == 1 ? mapped : 256 + slot;
  colour = vec4(texelFetch(colours, ivec2(index, 0), 0).rgb, 1.0);
}
