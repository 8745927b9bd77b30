// The 3D surface of U_t (after common.wgsl), as in the paper's Figures 2, 3 and 7: a mesh over
// the scene's region whose heights the vertex shader evaluates from the same field uniforms as
// the 2D pass, clipped at a height, coloured through the heat scale, Lambert-lit, with the
// isolines drawn on it and, on a second instance, projected on the floor.

struct Surface {
    view_projection: mat4x4<f32>,
    // The region's corner (relative to the field's centre) and its size, in metres.
    grid: vec4<f32>,
    // U_t at height 0, U_t where the surface is clipped, metres of height per unit of U_t, the
    // floor's height.
    height: vec4<f32>,
    // The direction towards the light, and the mesh's nodes per side.
    light: vec4<f32>,
};

@group(1) @binding(0) var<uniform> surface: Surface;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) u: f32,
    @location(1) normal: vec3<f32>,
    @location(2) on_floor: f32,
};

@vertex
fn vs_surface(@builtin(vertex_index) index: u32, @builtin(instance_index) instance: u32) -> VertexOut {
    let n = u32(surface.light.w);
    let i = index % n;
    let j = index / n;
    let p = surface.grid.xy + surface.grid.zw * vec2<f32>(f32(i), f32(j)) / f32(n - 1u);
    let low = surface.height.x;
    let top = surface.height.y;
    let scale = surface.height.z;
    var out: VertexOut;
    var u: f32;
    var z: f32;
    var slope = vec2<f32>(0.0, 0.0);
    if (instance == 1u) {
        // The floor is flat: U_t for its colour and isolines, no gradient.
        u = potential(p);
        z = surface.height.w;
        out.on_floor = 1.0;
    } else {
        let field_at_p = potential_and_gradient(p);
        u = field_at_p.x;
        z = (min(u, top) - low) * scale;
        if (u <= top) {
            slope = field_at_p.yz * scale;
        }
        out.on_floor = 0.0;
    }
    out.clip = surface.view_projection * vec4<f32>(p.x, p.y, z, 1.0);
    out.u = u;
    out.normal = normalize(vec3<f32>(-slope.x, -slope.y, 1.0));
    return out;
}

@fragment
fn fs_surface(in: VertexOut) -> @location(0) vec4<f32> {
    let pixel_change = fwidth(in.u);
    let heat = textureSampleLevel(colormap, colormap_sampler, vec2<f32>(heat_position(in.u), 0.5), 0.0).rgb;
    var rgb: vec3<f32>;
    if (in.on_floor > 0.5) {
        // The floor: the colour map faded towards white, under the projected isolines.
        rgb = mix(heat, vec3<f32>(1.0, 1.0, 1.0), 0.75);
    } else {
        let light = normalize(surface.light.xyz);
        let diffuse = max(dot(normalize(in.normal), light), 0.0);
        rgb = heat * (0.35 + 0.75 * diffuse);
    }
    rgb = to_output(rgb);
    let clipped = in.u > surface.height.y && in.on_floor < 0.5;
    if (field.lines.w > 0.5 && !clipped) {
        let d = isoline_distance(in.u, pixel_change);
        let coverage = clamp(0.5 * field.lines.y + 0.5 - d, 0.0, 1.0) * field.line_color.a;
        var line = field.line_color.rgb;
        if (in.on_floor > 0.5) {
            line = to_output(vec3<f32>(0.25, 0.25, 0.3));
        }
        rgb = mix(rgb, line, coverage);
    }
    return vec4<f32>(rgb, 1.0);
}
