//! The wgpu renderer of the 3D view: pipelines, meshes and buffers built once; per frame only
//! the uniforms, the instances and the line vertices are uploaded (`prepare`), then drawn into
//! a render pass (`paint`): the app's 3D view through an egui paint callback
//! (`app::render`), offscreen frames (`render_offscreen`) for tests, screenshots and the
//! learning environments' `rgb_array`.

use super::scene::{Globals, Instance, LineVertex, Mesh, SceneFrame};
use wgpu::util::DeviceExt;

/// The WGSL source (also validated with naga by the tests).
pub const SCENE_WGSL: &str = include_str!("../../shaders/scene.wgsl");

/// The depth format the app asks eframe for (24-bit depth).
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;

/// The most mesh instances and line vertices a frame can draw.
const MAX_INSTANCES: usize = 1024;
const MAX_LINE_VERTICES: usize = 16384;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Vertex {
    position: [f32; 3],
    normal: [f32; 3],
}

fn cube() -> (Vec<Vertex>, Vec<u32>) {
    let mut v = Vec::new();
    let mut i = Vec::new();
    let faces: [([f32; 3], [f32; 3], [f32; 3]); 6] = [
        ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
        ([-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
        ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]),
        ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        ([0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]),
    ];
    for (n, a, b) in faces {
        let base = v.len() as u32;
        for (sa, sb) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            let p = [
                0.5 * (n[0] + sa * a[0] + sb * b[0]),
                0.5 * (n[1] + sa * a[1] + sb * b[1]),
                0.5 * (n[2] + sa * a[2] + sb * b[2]),
            ];
            v.push(Vertex {
                position: p,
                normal: n,
            });
        }
        i.extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
    }
    (v, i)
}

fn cylinder(segments: u32) -> (Vec<Vertex>, Vec<u32>) {
    let mut v = Vec::new();
    let mut i = Vec::new();
    for k in 0..=segments {
        let a = k as f32 / segments as f32 * std::f32::consts::TAU;
        let (s, c) = a.sin_cos();
        v.push(Vertex {
            position: [c, s, 0.0],
            normal: [c, s, 0.0],
        });
        v.push(Vertex {
            position: [c, s, 1.0],
            normal: [c, s, 0.0],
        });
    }
    for k in 0..segments {
        let b = 2 * k;
        i.extend_from_slice(&[b, b + 2, b + 1, b + 1, b + 2, b + 3]);
    }
    for (z, nz) in [(0.0f32, -1.0f32), (1.0, 1.0)] {
        let centre = v.len() as u32;
        v.push(Vertex {
            position: [0.0, 0.0, z],
            normal: [0.0, 0.0, nz],
        });
        for k in 0..=segments {
            let a = k as f32 / segments as f32 * std::f32::consts::TAU;
            let (s, c) = a.sin_cos();
            v.push(Vertex {
                position: [c, s, z],
                normal: [0.0, 0.0, nz],
            });
        }
        for k in 0..segments {
            let (p, q) = (centre + 1 + k, centre + 2 + k);
            if nz > 0.0 {
                i.extend_from_slice(&[centre, p, q]);
            } else {
                i.extend_from_slice(&[centre, q, p]);
            }
        }
    }
    (v, i)
}

fn sphere(rings: u32, segments: u32) -> (Vec<Vertex>, Vec<u32>) {
    let mut v = Vec::new();
    let mut i = Vec::new();
    for r in 0..=rings {
        let theta = r as f32 / rings as f32 * std::f32::consts::PI;
        let (st, ct) = theta.sin_cos();
        for k in 0..=segments {
            let phi = k as f32 / segments as f32 * std::f32::consts::TAU;
            let (sp, cp) = phi.sin_cos();
            let n = [st * cp, st * sp, ct];
            v.push(Vertex {
                position: n,
                normal: n,
            });
        }
    }
    let w = segments + 1;
    for r in 0..rings {
        for k in 0..segments {
            let a = r * w + k;
            let b = a + w;
            i.extend_from_slice(&[a, b, a + 1, a + 1, b, b + 1]);
        }
    }
    (v, i)
}

/// GPU resources of the scene, built once.
#[derive(Debug)]
pub struct SceneRenderer {
    mesh_pipeline: wgpu::RenderPipeline,
    line_pipeline: wgpu::RenderPipeline,
    globals: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    /// Per mesh: (first index, index count, base vertex: always 0, see `new`).
    ranges: [(u32, u32, i32); 3],
    instances: wgpu::Buffer,
    lines: wgpu::Buffer,
    /// Per mesh: instance range of the current frame.
    frame_instances: [std::ops::Range<u32>; 3],
    frame_lines: u32,
}

impl SceneRenderer {
    /// Build pipelines and buffers for a colour target format and a depth format.
    pub fn new(
        device: &wgpu::Device,
        color_format: wgpu::TextureFormat,
        depth_format: Option<wgpu::TextureFormat>,
    ) -> Self {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("qms scene"),
            source: wgpu::ShaderSource::Wgsl(SCENE_WGSL.into()),
        });
        let bgl = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("qms globals"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("qms scene"),
            bind_group_layouts: &[Some(&bgl)],
            immediate_size: 0,
        });
        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("qms globals"),
            size: std::mem::size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("qms globals"),
            layout: &bgl,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: globals.as_entire_binding(),
            }],
        });
        let blend = Some(wgpu::BlendState::ALPHA_BLENDING);
        let depth = |write: bool| {
            depth_format.map(|format| wgpu::DepthStencilState {
                format,
                depth_write_enabled: Some(write),
                depth_compare: Some(wgpu::CompareFunction::LessEqual),
                stencil: wgpu::StencilState::default(),
                bias: wgpu::DepthBiasState::default(),
            })
        };
        let mesh_attrs = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
        let inst_attrs = wgpu::vertex_attr_array![2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4, 6 => Float32x4];
        let pipeline = |label: &str,
                        (vs, fs): (&str, &str),
                        buffers: &[Option<wgpu::VertexBufferLayout<'_>>],
                        topology: wgpu::PrimitiveTopology,
                        depth_write: bool| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&layout),
                vertex: wgpu::VertexState {
                    module: &shader,
                    entry_point: Some(vs),
                    compilation_options: Default::default(),
                    buffers,
                },
                primitive: wgpu::PrimitiveState {
                    topology,
                    cull_mode: None,
                    ..Default::default()
                },
                depth_stencil: depth(depth_write),
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &shader,
                    entry_point: Some(fs),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: color_format,
                        blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let mesh_pipeline = pipeline(
            "qms meshes",
            ("vs_mesh", "fs_mesh"),
            &[
                Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<Vertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &mesh_attrs,
                }),
                Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<Instance>() as u64,
                    step_mode: wgpu::VertexStepMode::Instance,
                    attributes: &inst_attrs,
                }),
            ],
            wgpu::PrimitiveTopology::TriangleList,
            true,
        );
        let line_attrs = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x4];
        let line_pipeline = pipeline(
            "qms lines",
            ("vs_line", "fs_line"),
            &[Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<LineVertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &line_attrs,
            })],
            wgpu::PrimitiveTopology::LineList,
            false,
        );
        let mut all_v: Vec<Vertex> = Vec::new();
        let mut all_i: Vec<u32> = Vec::new();
        let mut ranges = [(0u32, 0u32, 0i32); 3];
        for (k, (v, i)) in [cube(), cylinder(24), sphere(12, 20)]
            .into_iter()
            .enumerate()
        {
            // Indices carry the vertex offset: WebGL2 has no base vertex in instanced draws.
            let base = all_v.len() as u32;
            ranges[k] = (all_i.len() as u32, i.len() as u32, 0);
            all_v.extend(v);
            all_i.extend(i.into_iter().map(|x| x + base));
        }
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("qms mesh vertices"),
            contents: bytemuck::cast_slice(&all_v),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("qms mesh indices"),
            contents: bytemuck::cast_slice(&all_i),
            usage: wgpu::BufferUsages::INDEX,
        });
        let instances = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("qms instances"),
            size: (MAX_INSTANCES * std::mem::size_of::<Instance>()) as u64,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let lines = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("qms lines"),
            size: (MAX_LINE_VERTICES * std::mem::size_of::<LineVertex>()) as u64,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Self {
            mesh_pipeline,
            line_pipeline,
            globals,
            bind_group,
            vertices,
            indices,
            ranges,
            instances,
            lines,
            frame_instances: [0..0, 0..0, 0..0],
            frame_lines: 0,
        }
    }

    /// Upload a frame (uniforms, instances, lines): everything per frame goes through here.
    pub fn prepare(&mut self, queue: &wgpu::Queue, frame: &SceneFrame) {
        if let Some(g) = &frame.globals {
            queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(g));
        }
        let mut all: Vec<Instance> = Vec::with_capacity(frame.instance_count().min(MAX_INSTANCES));
        for k in 0..3 {
            let start = all.len();
            let room = MAX_INSTANCES - start;
            all.extend(frame.instances[k].iter().take(room));
            self.frame_instances[k] = start as u32..all.len() as u32;
        }
        if !all.is_empty() {
            queue.write_buffer(&self.instances, 0, bytemuck::cast_slice(&all));
        }
        let n = frame.lines.len().min(MAX_LINE_VERTICES) & !1;
        if n > 0 {
            queue.write_buffer(&self.lines, 0, bytemuck::cast_slice(&frame.lines[..n]));
        }
        self.frame_lines = n as u32;
    }

    /// Draw the prepared frame into a render pass.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_bind_group(0, &self.bind_group, &[]);
        if self.frame_lines > 0 {
            pass.set_pipeline(&self.line_pipeline);
            pass.set_vertex_buffer(0, self.lines.slice(..));
            pass.draw(0..self.frame_lines, 0..1);
        }
        pass.set_pipeline(&self.mesh_pipeline);
        pass.set_vertex_buffer(0, self.vertices.slice(..));
        pass.set_vertex_buffer(1, self.instances.slice(..));
        pass.set_index_buffer(self.indices.slice(..), wgpu::IndexFormat::Uint32);
        for k in [Mesh::Cube, Mesh::Cylinder, Mesh::Sphere] {
            let (first, count, base) = self.ranges[k as usize];
            let inst = self.frame_instances[k as usize].clone();
            if !inst.is_empty() {
                pass.draw_indexed(first..first + count, base, inst);
            }
        }
    }
}

/// Render a frame offscreen into an RGBA8 image of `width` x `height` (for tests and
/// screenshots): rows top to bottom, 4 bytes per pixel.
pub fn render_offscreen(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    frame: &SceneFrame,
    width: u32,
    height: u32,
) -> Vec<u8> {
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let mut renderer = SceneRenderer::new(device, format, Some(DEPTH_FORMAT));
    let extent = wgpu::Extent3d {
        width,
        height,
        depth_or_array_layers: 1,
    };
    let color = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("qms offscreen colour"),
        size: extent,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let depth = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("qms offscreen depth"),
        size: extent,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: DEPTH_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
        view_formats: &[],
    });
    let color_view = color.create_view(&Default::default());
    let depth_view = depth.create_view(&Default::default());
    renderer.prepare(queue, frame);
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("qms offscreen"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &color_view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::WHITE),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &depth_view,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Store,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        renderer.paint(&mut pass);
    }
    let padded = (width * 4).div_ceil(256) * 256;
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("qms readback"),
        size: (padded * height) as u64,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture: &color,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &readback,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(height),
            },
        },
        extent,
    );
    queue.submit([encoder.finish()]);
    let slice = readback.slice(..);
    slice.map_async(wgpu::MapMode::Read, |_| {});
    let _ = device.poll(wgpu::PollType::wait_indefinitely());
    let mut out = Vec::with_capacity((width * height * 4) as usize);
    if let Ok(data) = slice.get_mapped_range() {
        for row in 0..height as usize {
            let start = row * padded as usize;
            out.extend_from_slice(&data[start..start + width as usize * 4]);
        }
    }
    out
}
