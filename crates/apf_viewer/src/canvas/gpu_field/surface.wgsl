// The 3D surface of U_t (after common.wgsl), as in the paper's Figures 2, 3 and 7: a mesh over
// the scene's region whose heights the vertex shader evaluates from the same field uniforms as
// the 2D pass, clipped at a height, coloured through the heat scale, Lambert-lit, with the
// isolines drawn on it; and the floor, a quad evaluated per pixel, with the isolines projected.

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
};

// Mesh node (i, j) of the region, relative to the field's centre.
fn node(i: u32, j: u32) -> vec2<f32> {
    let n = u32(surface.light.w);
    return surface.grid.xy + surface.grid.zw * vec2<f32>(f32(i), f32(j)) / f32(n - 1u);
}

// The vertex of node (i, j), given U_t and ∇U_t there.
fn surface_vertex(i: u32, j: u32, field_at_p: vec3<f32>) -> VertexOut {
    let p = node(i, j);
    let low = surface.height.x;
    let top = surface.height.y;
    let scale = surface.height.z;
    let u = field_at_p.x;
    let z = (min(u, top) - low) * scale;
    var slope = vec2<f32>(0.0, 0.0);
    if (u <= top) {
        slope = field_at_p.yz * scale;
    }
    var out: VertexOut;
    out.clip = surface.view_projection * vec4<f32>(p.x, p.y, z, 1.0);
    out.u = u;
    out.normal = normalize(vec3<f32>(-slope.x, -slope.y, 1.0));
    return out;
}

// The mesh, each vertex evaluating the field (where no float target holds the heights).
@vertex
fn vs_surface(@builtin(vertex_index) index: u32) -> VertexOut {
    let n = u32(surface.light.w);
    let i = index % n;
    let j = index / n;
    return surface_vertex(i, j, potential_and_gradient(node(i, j)));
}

// U_t and ∇U_t at every node, texel (i, j) for node (i, j): written by the heights pass when
// the field or the region changes, read by the mesh's vertices, so that orbiting the camera
// evaluates no field.
@group(2) @binding(0) var heights: texture_2d<f32>;

// The mesh, each vertex reading its node's texel.
@vertex
fn vs_surface_cached(@builtin(vertex_index) index: u32) -> VertexOut {
    let n = u32(surface.light.w);
    let i = index % n;
    let j = index / n;
    return surface_vertex(i, j, textureLoad(heights, vec2<i32>(i32(i), i32(j)), 0).xyz);
}

// The heights pass: one triangle over the nodes' target, a node per pixel.
@vertex
fn vs_heights(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    return viewport_triangle(index);
}

@fragment
fn fs_heights(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(potential_and_gradient(node(u32(frag.x), u32(frag.y))), 0.0);
}

@fragment
fn fs_surface(in: VertexOut) -> @location(0) vec4<f32> {
    // fwidth in uniform control flow, before the clipped top branches off.
    let pixel_change = fwidth(in.u);
    let heat = textureSampleLevel(colormap, colormap_sampler, vec2<f32>(heat_position(in.u), 0.5), 0.0).rgb;
    let light = normalize(surface.light.xyz);
    let diffuse = max(dot(normalize(in.normal), light), 0.0);
    var rgb = to_output(heat * (0.35 + 0.75 * diffuse));
    // No isolines on the clipped top.
    if (in.u <= surface.height.y) {
        rgb = mix(rgb, field.line_color.rgb, isoline_coverage(in.u, pixel_change));
    }
    return vec4<f32>(rgb, 1.0);
}

struct FloorOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) p: vec2<f32>,
};

// The floor under the surface: one quad (two triangles) over the region, since it is flat.
@vertex
fn vs_floor(@builtin(vertex_index) index: u32) -> FloorOut {
    // The corners (0,0) (1,0) (1,1) and (0,0) (1,1) (0,1), a bit of x and y per vertex.
    let corner = vec2<f32>(f32((0x16u >> index) & 1u), f32((0x34u >> index) & 1u));
    let p = surface.grid.xy + surface.grid.zw * corner;
    var out: FloorOut;
    out.clip = surface.view_projection * vec4<f32>(p.x, p.y, surface.height.w, 1.0);
    out.p = p;
    return out;
}

// The floor per pixel: the colour map faded towards white, under the isolines projected on it.
@fragment
fn fs_floor(in: FloorOut) -> @location(0) vec4<f32> {
    let u = potential(in.p);
    let coverage = isoline_coverage(u, fwidth(u));
    let heat = textureSampleLevel(colormap, colormap_sampler, vec2<f32>(heat_position(u), 0.5), 0.0).rgb;
    let rgb = to_output(mix(heat, vec3<f32>(1.0, 1.0, 1.0), 0.75));
    return vec4<f32>(mix(rgb, to_output(vec3<f32>(0.25, 0.25, 0.3)), coverage), 1.0);
}
