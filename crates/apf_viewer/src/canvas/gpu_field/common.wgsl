// What the 2D field pass and the 3D surface share: the field's uniforms and colour map, U_t and
// ∇U_t (eqs. 1, 2, 5), the heat scale of the CPU path, and the isolines' distance in pixels.
//
// Coordinates are metres relative to the view's centre, so that f32 keeps its precision at any
// zoom: the CPU subtracts the centre from every position in f64 before uploading.
//
// The caps MAX_TERMS, MAX_LEVEL_VEC4, MAX_SHAPES, MAX_SHAPE_VEC4 (two per shape) and
// MAX_SEGMENTS come before this file, from gpu_field/mod.rs.

struct Field {
    // Canvas rect's centre in framebuffer pixels (x, y), pixels per metre, pixels per point.
    view: vec4<f32>,
    // The goal x_d (relative to the centre), σ, the number of Gaussian terms.
    goal: vec4<f32>,
    // The heat scale: low, high, knee, scaling (0 clamped, 1 log).
    heat: vec4<f32>,
    // Isolines: the number of levels, the width in pixels, 1 to draw the heatmap, 1 to draw the isolines.
    lines: vec4<f32>,
    // The isolines' colour, straight (not premultiplied) alpha, in the framebuffer's space.
    line_color: vec4<f32>,
    // 1 when the framebuffer is sRGB (the shader outputs linear colour), else 0; the heat
    // scale's normaliser (1 / log(1 + (high − low) / knee) for the log scale, 1 / (high − low)
    // for the clamped one, 0 for an empty range), so that a pixel takes one logarithm.
    output: vec4<f32>,
    // The number of walls and polygons, the number of their segments.
    shaped: vec4<f32>,
    // Each Gaussian term (a disc obstacle or an attractor): its centre (relative), its amplitude
    // (β or −α), its γ.
    terms: array<vec4<f32>, MAX_TERMS>,
    // The isoline levels, sorted ascending, four per vector.
    levels: array<vec4<f32>, MAX_LEVEL_VEC4>,
    // Two vectors per wall or polygon: its first segment, its number of segments, β, γ; then
    // its core's bounding circle's centre (relative), the distance from that centre beyond
    // which the core leaves the term out, and 1 for a polygon (0 for a wall).
    shapes: array<vec4<f32>, MAX_SHAPE_VEC4>,
    // The walls' and polygons' segments: each one's ends a (xy) and b (zw), relative.
    segments: array<vec4<f32>, MAX_SEGMENTS>,
};

@group(0) @binding(0) var<uniform> field: Field;
// The colour map: the 2D pass's samples are in the framebuffer's space (linear for an sRGB
// framebuffer, gamma-encoded otherwise), the surface's linear, for its lighting.
@group(0) @binding(1) var colormap: texture_2d<f32>;
@group(0) @binding(2) var colormap_sampler: sampler;

// p minus the nearest point of the segment a–b (a ≠ b).
fn segment_offset(p: vec2<f32>, segment: vec4<f32>) -> vec2<f32> {
    let a = segment.xy;
    let ab = segment.zw - a;
    let t = clamp(dot(p - a, ab) / max(dot(ab, ab), 1e-30), 0.0, 1.0);
    return p - (a + t * ab);
}

// p minus the nearest point of wall or polygon k's core, the gradient of d²/2: the nearest of
// its segments, or zero inside a polygon (the even–odd rule over its edges), as
// apf_core::Shape::nearest.
fn shape_offset(p: vec2<f32>, k: u32) -> vec2<f32> {
    let record = field.shapes[2u * k];
    let first = min(u32(record.x), MAX_SEGMENTS);
    let end = min(first + u32(record.y), MAX_SEGMENTS);
    var offset = vec2<f32>(0.0, 0.0);
    var nearest = 3.0e38;
    var inside = false;
    for (var j = first; j < end; j = j + 1u) {
        let segment = field.segments[j];
        let r = segment_offset(p, segment);
        let r2 = dot(r, r);
        if (r2 < nearest) {
            nearest = r2;
            offset = r;
        }
        // Does the edge cross the horizontal line through p, right of p?
        if ((segment.y > p.y) != (segment.w > p.y)) {
            let along = (p.y - segment.y) / (segment.w - segment.y);
            let x = segment.x + along * (segment.z - segment.x);
            if (p.x < x) {
                inside = !inside;
            }
        }
    }
    if (inside && field.shapes[2u * k + 1u].w > 0.5) {
        offset = vec2<f32>(0.0, 0.0);
    }
    return offset;
}

// Wall or polygon k's term at p: U_o = β exp(−γ d²/2) and ∇U_o = −γ U_o (p − nearest), both
// zero where the core leaves the term out (past its cutoff from the bounding circle's centre).
fn shaped_term(p: vec2<f32>, k: u32) -> vec3<f32> {
    let record = field.shapes[2u * k];
    let reach = field.shapes[2u * k + 1u];
    var term = vec3<f32>(0.0, 0.0, 0.0);
    let from_center = p - reach.xy;
    if (dot(from_center, from_center) <= reach.z * reach.z) {
        let r = shape_offset(p, k);
        let q = 0.5 * record.w * dot(r, r);
        // exp(−q) is below f32's resolution of any term past q = 104.
        if (q < 104.0) {
            let u = record.z * exp(-q);
            term = vec3<f32>(u, -record.w * u * r);
        }
    }
    return term;
}

fn potential(p: vec2<f32>) -> f32 {
    let to_goal = p - field.goal.xy;
    var u = 0.5 * field.goal.z * dot(to_goal, to_goal);
    let count = min(u32(field.goal.w), MAX_TERMS);
    for (var k = 0u; k < count; k = k + 1u) {
        let term = field.terms[k];
        let d = p - term.xy;
        let q = 0.5 * term.w * dot(d, d);
        // exp(−q) is below f32's resolution of any term past q = 104.
        if (q < 104.0) {
            u = u + term.z * exp(-q);
        }
    }
    let shapes = min(u32(field.shaped.x), MAX_SHAPES);
    for (var k = 0u; k < shapes; k = k + 1u) {
        u = u + shaped_term(p, k).x;
    }
    return u;
}

// U_t and ∇U_t at p in one pass over the terms, as (U, ∂U/∂x, ∂U/∂y): each term's exponential
// and each shape's nearest point serve both. ∇U_t = σ(p − x_d) − Σ A γ (p − c) exp(−γ|p − c|²/2)
// over the Gaussian terms, plus each wall's and polygon's −γ U_o (p − nearest).
fn potential_and_gradient(p: vec2<f32>) -> vec3<f32> {
    let to_goal = p - field.goal.xy;
    var out = vec3<f32>(0.5 * field.goal.z * dot(to_goal, to_goal), field.goal.z * to_goal);
    let count = min(u32(field.goal.w), MAX_TERMS);
    for (var k = 0u; k < count; k = k + 1u) {
        let term = field.terms[k];
        let d = p - term.xy;
        let q = 0.5 * term.w * dot(d, d);
        if (q < 104.0) {
            let u = term.z * exp(-q);
            out = out + vec3<f32>(u, -term.w * u * d);
        }
    }
    let shapes = min(u32(field.shaped.x), MAX_SHAPES);
    for (var k = 0u; k < shapes; k = k + 1u) {
        out = out + shaped_term(p, k);
    }
    return out;
}

fn level(k: u32) -> f32 {
    return field.levels[k / 4u][k % 4u];
}

// The heat scale's position of a value in [0, 1] (apf_core::analysis::HeatScale::position).
fn heat_position(u: f32) -> f32 {
    let low = field.heat.x;
    let knee = field.heat.z;
    var t: f32;
    if (field.heat.w > 0.5) {
        t = log(1.0 + max(u - low, 0.0) / knee) * field.output.y;
    } else {
        t = (u - low) * field.output.y;
    }
    return clamp(t, 0.0, 1.0);
}

// The distance in pixels from this pixel to the nearest isoline, from U_t's distance to the
// nearest level over |∇U_t| in pixels (fwidth).
fn isoline_distance(u: f32, pixel_change: f32) -> f32 {
    let count = u32(field.lines.x);
    if (count == 0u) {
        return 1e9;
    }
    // The first level above u, by bisection over the sorted levels.
    var lo = 0u;
    var hi = count;
    loop {
        if (lo >= hi) {
            break;
        }
        let mid = (lo + hi) / 2u;
        if (level(mid) < u) {
            lo = mid + 1u;
        } else {
            hi = mid;
        }
    }
    var nearest = 1e30;
    if (lo < count) {
        nearest = min(nearest, abs(level(lo) - u));
    }
    if (lo > 0u) {
        nearest = min(nearest, abs(u - level(lo - 1u)));
    }
    return nearest / max(pixel_change, 1e-30);
}

// How much of this pixel the nearest isoline covers, where U_t is `u` and changes by
// `pixel_change` across a pixel (fwidth, taken in uniform control flow by the caller): lines of
// the uniforms' width in pixels, anti-aliased over one pixel, at the line colour's alpha; 0
// when the isolines are off.
fn isoline_coverage(u: f32, pixel_change: f32) -> f32 {
    if (field.lines.w < 0.5) {
        return 0.0;
    }
    let d = isoline_distance(u, pixel_change);
    return clamp(0.5 * field.lines.y + 0.5 - d, 0.0, 1.0) * field.line_color.a;
}

fn to_output(linear: vec3<f32>) -> vec3<f32> {
    if (field.output.x > 0.5) {
        return linear;
    }
    // A non-sRGB framebuffer holds gamma-encoded values, as egui writes them.
    let cutoff = linear < vec3<f32>(0.0031308);
    let low = linear * 12.92;
    let high = 1.055 * pow(linear, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, cutoff);
}

// Vertex `index` of the one triangle that covers the viewport, in clip space.
fn viewport_triangle(index: u32) -> vec4<f32> {
    let x = f32((index << 1u) & 2u) * 2.0 - 1.0;
    let y = f32(index & 2u) * 2.0 - 1.0;
    return vec4<f32>(x, y, 0.0, 1.0);
}
