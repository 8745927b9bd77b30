// The 2D field pass (after common.wgsl): U_t per pixel through the heat scale and the colour
// map of the CPU path, with the isolines at the core's levels drawn at a constant width in
// pixels and anti-aliased from the screen-space derivative of U_t.

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    // egui sets the viewport to the canvas rect.
    return viewport_triangle(index);
}

@fragment
fn fs_main(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    // Framebuffer y grows downwards, world y upwards.
    let offset = (frag.xy - field.view.xy) / field.view.z;
    let p = vec2<f32>(offset.x, -offset.y);
    let u = potential(p);
    // |∇U_t| in pixels, from the derivatives of the quad of pixels (uniform control flow).
    let pixel_change = fwidth(u);
    var color = vec4<f32>(0.0, 0.0, 0.0, 0.0);
    if (field.lines.z > 0.5) {
        let t = heat_position(u);
        // This pass's colour map is in the framebuffer's space already.
        let heat = textureSampleLevel(colormap, colormap_sampler, vec2<f32>(t, 0.5), 0.0).rgb;
        color = vec4<f32>(heat, 1.0);
    }
    if (field.lines.w > 0.5) {
        let coverage = isoline_coverage(u, pixel_change);
        // Over: the line's colour (already in the framebuffer's space) on what is below.
        let below = color.rgb * color.a;
        let rgb = field.line_color.rgb * coverage + below * (1.0 - coverage);
        let a = coverage + color.a * (1.0 - coverage);
        color = vec4<f32>(rgb, a);
        // Premultiplied output (egui blends with ONE, ONE_MINUS_SRC_ALPHA).
        return color;
    }
    return vec4<f32>(color.rgb * color.a, color.a);
}
