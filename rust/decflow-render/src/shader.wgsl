// Smooth-shaded, lit mesh (decflow-render). Per-vertex position, normal and colour.
struct Globals {
    view_proj: mat4x4<f32>,
    eye: vec4<f32>,        // camera position (world)
    light_dir: vec4<f32>,  // direction towards the key light (world, unit)
    params: vec4<f32>,     // x: 1 = encode sRGB in the shader (linear swapchain), 0 = hardware sRGB
};
@group(0) @binding(0) var<uniform> g: Globals;

struct VsIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec3<f32>,
};
struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec3<f32>,
};

@vertex
fn vs_main(v: VsIn) -> VsOut {
    var o: VsOut;
    o.clip = g.view_proj * vec4<f32>(v.position, 1.0);
    o.world = v.position;
    o.normal = v.normal;
    o.color = v.color;
    return o;
}

fn to_srgb(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

@fragment
fn fs_main(i: VsOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    var n = normalize(i.normal);
    if (!front) { n = -n; }             // two-sided lighting: inconsistent or open meshes still read
    let v = normalize(g.eye.xyz - i.world);
    let l = g.light_dir.xyz;
    let h = normalize(l + v);
    let diffuse = max(dot(n, l), 0.0);
    let fill = 0.35 * max(dot(n, -l), 0.0);
    let spec = pow(max(dot(n, h), 0.0), 48.0) * 0.25;
    var c = i.color * (0.18 + 0.72 * diffuse + fill) + vec3<f32>(spec);
    c = clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
    if (g.params.x > 0.5) { c = to_srgb(c); }
    return vec4<f32>(c, 1.0);
}

// Wireframe: the same vertices drawn as a line list over the shaded surface.
@fragment
fn fs_line(i: VsOut) -> @location(0) vec4<f32> {
    var c = vec3<f32>(0.08, 0.09, 0.11);
    if (g.params.x > 0.5) { c = to_srgb(c); }
    return vec4<f32>(c, 1.0);
}
