#version 330 core
// Puts the volume layer (smoke, flames and particles drawn at a lower resolution) over the
// picture: the layer holds colour premultiplied over black and the transmittance in alpha, so the
// Blend::kComposite draw makes colour + transmittance * picture. Bilinear upsampling (the
// texture's filter); no depth awareness: at the edges of opaque things the layer blurs by up to
// one layer pixel (docs/bench/viewer-frame-rate.md measures what that costs).

uniform sampler2D u_layer;

in vec2 v_uv;

out vec4 o_colour;

void main() { o_colour = texture(u_layer, v_uv); }
