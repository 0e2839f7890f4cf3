// QMS scene shader: lit meshes (instanced, per-instance model matrix and colour) and
// coloured lines (grid, axes, trail, IK ghost). World frame: Z up, metres.

struct Globals {
    view_proj: mat4x4<f32>,
    // xyz: direction towards the light (world), w: ambient term.
    light_dir: vec4<f32>,
    // xyz: camera position (world).
    eye: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

struct MeshIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) model_0: vec4<f32>,
    @location(3) model_1: vec4<f32>,
    @location(4) model_2: vec4<f32>,
    @location(5) model_3: vec4<f32>,
    @location(6) color: vec4<f32>,
};

struct MeshOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world_normal: vec3<f32>,
    @location(1) world_pos: vec3<f32>,
    @location(2) color: vec4<f32>,
};

@vertex
fn vs_mesh(v: MeshIn) -> MeshOut {
    let model = mat4x4<f32>(v.model_0, v.model_1, v.model_2, v.model_3);
    let world = model * vec4<f32>(v.position, 1.0);
    // Model matrices are rotations times per-axis scales: transform normals by the
    // inverse-transpose, approximated by the model matrix and a renormalization, exact for
    // the uniform and axis-aligned scales the scene uses.
    let n = (model * vec4<f32>(v.normal, 0.0)).xyz;
    var out: MeshOut;
    out.clip = globals.view_proj * world;
    out.world_normal = n;
    out.world_pos = world.xyz;
    out.color = v.color;
    return out;
}

@fragment
fn fs_mesh(in: MeshOut) -> @location(0) vec4<f32> {
    let n = normalize(in.world_normal);
    let l = normalize(globals.light_dir.xyz);
    let diffuse = max(dot(n, l), 0.0);
    let view = normalize(globals.eye.xyz - in.world_pos);
    let half_vec = normalize(l + view);
    let specular = pow(max(dot(n, half_vec), 0.0), 32.0) * 0.25;
    let ambient = globals.light_dir.w;
    let rgb = in.color.rgb * (ambient + (1.0 - ambient) * diffuse) + vec3<f32>(specular);
    return vec4<f32>(rgb, in.color.a);
}

struct LineIn {
    @location(0) position: vec3<f32>,
    @location(1) color: vec4<f32>,
};

struct LineOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
};

@vertex
fn vs_line(v: LineIn) -> LineOut {
    var out: LineOut;
    out.clip = globals.view_proj * vec4<f32>(v.position, 1.0);
    out.color = v.color;
    return out;
}

@fragment
fn fs_line(in: LineOut) -> @location(0) vec4<f32> {
    return in.color;
}
