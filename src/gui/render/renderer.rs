//! The wgpu renderer of the 3D view, without egui: it draws a [`SceneFrame`] (instanced lit
//! meshes, unlit lines) into its own colour + depth target, multisampled where the adapter
//! can, and copies that image into a render pass it is handed (egui's, which has no depth
//! attachment: hence the offscreen target). Pipelines, buffers and uniforms live here.

use super::frame::{LineVertex, MeshInstance, SceneFrame};
use super::mesh::{build_mesh, MeshKind, MeshVertex, MESH_KINDS};
use eframe::wgpu;
use nalgebra::Matrix4;
use std::ops::Range;

/// The uniforms of the scene shader (`Globals` in `shaders/scene.wgsl`).
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
struct Globals {
    view_proj: [[f32; 4]; 4],
    light_dir: [f32; 4],
    eye: [f32; 4],
}

/// One mesh instance as the instance buffer holds it: the model matrix, the normal matrix
/// (inverse transpose of its upper 3x3) and the colour.
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
struct InstanceRaw {
    model: [[f32; 4]; 4],
    normal: [[f32; 4]; 3],
    color: [f32; 4],
}

impl InstanceRaw {
    fn new(m: &MeshInstance) -> Self {
        let upper = m.model.fixed_view::<3, 3>(0, 0).into_owned();
        // A degenerate scale gives no inverse; the identity keeps the lighting sane.
        let n = upper
            .try_inverse()
            .map(|i| i.transpose())
            .unwrap_or_else(nalgebra::Matrix3::identity);
        let col4 = |c: usize| {
            [
                m.model[(0, c)],
                m.model[(1, c)],
                m.model[(2, c)],
                m.model[(3, c)],
            ]
        };
        let ncol = |c: usize| [n[(0, c)], n[(1, c)], n[(2, c)], 0.0];
        Self {
            model: [col4(0), col4(1), col4(2), col4(3)],
            normal: [ncol(0), ncol(1), ncol(2)],
            color: m.color,
        }
    }
}

/// Per-vertex attributes of the mesh pipeline: position, normal (`shaders/scene.wgsl`).
const MESH_VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 2] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
/// Per-instance attributes of the mesh pipeline: the columns of [`InstanceRaw`].
const INSTANCE_ATTRIBUTES: [wgpu::VertexAttribute; 8] = wgpu::vertex_attr_array![
    2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4,
    6 => Float32x4, 7 => Float32x4, 8 => Float32x4, 9 => Float32x4
];
/// Per-vertex attributes of the line pipeline: position, colour.
const LINE_VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 2] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x4];

/// The mesh pipeline's vertex buffers: the meshes' vertices, the instances.
const MESH_BUFFERS: [Option<wgpu::VertexBufferLayout<'static>>; 2] = [
    Some(wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<MeshVertex>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &MESH_VERTEX_ATTRIBUTES,
    }),
    Some(wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<InstanceRaw>() as u64,
        step_mode: wgpu::VertexStepMode::Instance,
        attributes: &INSTANCE_ATTRIBUTES,
    }),
];
/// The line pipeline's vertex buffer.
const LINE_BUFFERS: [Option<wgpu::VertexBufferLayout<'static>>; 1] =
    [Some(wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<LineVertex>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &LINE_VERTEX_ATTRIBUTES,
    })];

/// The offscreen image's format: plain 8-bit, gamma-space like egui's own textures.
const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// The offscreen depth buffer's format.
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// The offscreen target at one size: the colour image (multisampled and resolved, or single),
/// its depth buffer, and the bind group the blit samples the resolved image through.
struct Target {
    size_px: [u32; 2],
    msaa_view: Option<wgpu::TextureView>,
    resolve_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    blit_bind_group: wgpu::BindGroup,
}

/// GPU resources of the 3D view (the paint callback keeps them in egui_wgpu's
/// `callback_resources`).
pub struct SceneRenderer {
    mesh_pipeline: wgpu::RenderPipeline,
    line_pipeline: wgpu::RenderPipeline,
    blit_pipeline: wgpu::RenderPipeline,
    globals_buffer: wgpu::Buffer,
    globals_bind_group: wgpu::BindGroup,
    mesh_buffer: wgpu::Buffer,
    mesh_ranges: Vec<(MeshKind, Range<u32>)>,
    instance_buffer: wgpu::Buffer,
    instance_capacity: usize,
    line_buffer: wgpu::Buffer,
    line_capacity: usize,
    blit_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    sample_count: u32,
    target: Option<Target>,
    /// What this frame's `prepare` drew: (instance ranges per mesh, line vertex count).
    drawn: Vec<(MeshKind, Range<u32>)>,
}

/// The WGSL of the scene, embedded so the web build has it.
pub const SCENE_WGSL: &str = include_str!("../../../shaders/scene.wgsl");
/// The WGSL of the blit into egui's pass.
pub const BLIT_WGSL: &str = include_str!("../../../shaders/blit.wgsl");

impl SceneRenderer {
    /// Creates the pipelines for egui's render target format `target_format`.
    pub fn new(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        adapter: &wgpu::Adapter,
        target_format: wgpu::TextureFormat,
    ) -> Self {
        let sample_count = sample_count(adapter);
        let scene_module = shader_module(device, "rins_scene", SCENE_WGSL);
        let blit_module = shader_module(device, "rins_blit", BLIT_WGSL);
        let globals = GlobalsBinding::new(device);
        let [mesh_pipeline, line_pipeline] =
            scene_pipelines(device, &globals.layout, &scene_module, sample_count);
        let blit_layout = blit_layout(device);
        let blit_pipeline = blit_pipeline(device, &blit_layout, &blit_module, target_format);
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("rins_blit_sampler"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        let (mesh_buffer, mesh_ranges) = mesh_buffer(device, queue);
        let instance_capacity = 64;
        let line_capacity = 1024;
        Self {
            mesh_pipeline,
            line_pipeline,
            blit_pipeline,
            globals_buffer: globals.buffer,
            globals_bind_group: globals.bind_group,
            mesh_buffer,
            mesh_ranges,
            instance_buffer: instance_buffer(device, instance_capacity),
            instance_capacity,
            line_buffer: line_buffer(device, line_capacity),
            line_capacity,
            blit_layout,
            sampler,
            sample_count,
            target: None,
            drawn: Vec::new(),
        }
    }

    fn ensure_target(&mut self, device: &wgpu::Device, size_px: [u32; 2]) {
        if self.target.as_ref().is_some_and(|t| t.size_px == size_px) {
            return;
        }
        let size = wgpu::Extent3d {
            width: size_px[0],
            height: size_px[1],
            depth_or_array_layers: 1,
        };
        let texture = |label, format, samples, usage| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size,
                    mip_level_count: 1,
                    sample_count: samples,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        };
        let resolve_view = texture(
            "rins_scene_color",
            COLOR_FORMAT,
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
        );
        let msaa_view = (self.sample_count > 1).then(|| {
            texture(
                "rins_scene_color_msaa",
                COLOR_FORMAT,
                self.sample_count,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
        });
        let depth_view = texture(
            "rins_scene_depth",
            DEPTH_FORMAT,
            self.sample_count,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        let blit_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("rins_blit_bind_group"),
            layout: &self.blit_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&resolve_view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
            ],
        });
        self.target = Some(Target {
            size_px,
            msaa_view,
            resolve_view,
            depth_view,
            blit_bind_group,
        });
    }

    /// Draws `frame` into the offscreen target (`size_px`, made or remade to fit), recording
    /// into `encoder`.
    pub(super) fn draw_offscreen(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        frame: &SceneFrame,
        size_px: [u32; 2],
    ) {
        self.ensure_target(device, size_px);
        let globals = Globals {
            view_proj: mat4_cols(&frame.view_proj),
            light_dir: [frame.light_dir.x, frame.light_dir.y, frame.light_dir.z, 0.0],
            eye: [frame.eye.x, frame.eye.y, frame.eye.z, 1.0],
        };
        queue.write_buffer(&self.globals_buffer, 0, bytemuck::bytes_of(&globals));
        self.upload_instances(device, queue, &frame.meshes);
        let line_count = self.upload_lines(device, queue, &frame.lines);
        self.record_pass(encoder, frame.clear_color, line_count);
    }

    /// Writes the mesh instances, sorted by mesh, into the instance buffer (grown to fit) and
    /// notes each mesh's range of them in `drawn`.
    fn upload_instances(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        meshes: &[MeshInstance],
    ) {
        let mut sorted: Vec<&MeshInstance> = meshes.iter().collect();
        sorted.sort_by_key(|m| m.mesh);
        let raw: Vec<InstanceRaw> = sorted.iter().map(|m| InstanceRaw::new(m)).collect();
        self.drawn.clear();
        let mut start = 0u32;
        for kind in MESH_KINDS {
            let count = sorted.iter().filter(|m| m.mesh == kind).count() as u32;
            if count > 0 {
                self.drawn.push((kind, start..start + count));
            }
            start += count;
        }
        if raw.len() > self.instance_capacity {
            self.instance_capacity = raw.len().next_power_of_two();
            self.instance_buffer = instance_buffer(device, self.instance_capacity);
        }
        if !raw.is_empty() {
            queue.write_buffer(&self.instance_buffer, 0, bytemuck::cast_slice(&raw));
        }
    }

    /// Writes the line vertices (whole segments) into the line buffer, grown to fit; returns
    /// how many it holds.
    fn upload_lines(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        lines: &[LineVertex],
    ) -> usize {
        let line_count = lines.len() & !1;
        if line_count > self.line_capacity {
            self.line_capacity = line_count.next_power_of_two();
            self.line_buffer = line_buffer(device, self.line_capacity);
        }
        if line_count > 0 {
            queue.write_buffer(
                &self.line_buffer,
                0,
                bytemuck::cast_slice(&lines[..line_count]),
            );
        }
        line_count
    }

    /// The scene's pass into the offscreen target: cleared to `clear_color`, the meshes of
    /// `drawn`, then `line_count` line vertices.
    fn record_pass(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        clear_color: [f32; 4],
        line_count: usize,
    ) {
        let Some(target) = &self.target else {
            return;
        };
        let [r, g, b, a] = clear_color.map(f64::from);
        let (view, resolve_target) = match &target.msaa_view {
            Some(msaa) => (msaa, Some(&target.resolve_view)),
            None => (&target.resolve_view, None),
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("rins_scene_pass"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                resolve_target,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                    store: wgpu::StoreOp::Store,
                },
                depth_slice: None,
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &target.depth_view,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            occlusion_query_set: None,
            timestamp_writes: None,
            multiview_mask: None,
        });
        pass.set_bind_group(0, &self.globals_bind_group, &[]);
        if !self.drawn.is_empty() {
            pass.set_pipeline(&self.mesh_pipeline);
            pass.set_vertex_buffer(0, self.mesh_buffer.slice(..));
            pass.set_vertex_buffer(1, self.instance_buffer.slice(..));
            for (kind, instances) in &self.drawn {
                if let Some((_, vertices)) = self.mesh_ranges.iter().find(|(k, _)| k == kind) {
                    pass.draw(vertices.clone(), instances.clone());
                }
            }
        }
        if line_count > 0 {
            pass.set_pipeline(&self.line_pipeline);
            pass.set_vertex_buffer(0, self.line_buffer.slice(..));
            pass.draw(0..line_count as u32, 0..1);
        }
    }

    /// Copies the offscreen image into egui's pass (nothing before the first frame is drawn).
    pub(super) fn blit(&self, render_pass: &mut wgpu::RenderPass<'static>) {
        if let Some(target) = &self.target {
            render_pass.set_pipeline(&self.blit_pipeline);
            render_pass.set_bind_group(0, &target.blit_bind_group, &[]);
            render_pass.draw(0..3, 0..1);
        }
    }
}

/// 4x MSAA where the adapter can do it on our formats (lavapipe and WebGL2 can), else none.
fn sample_count(adapter: &wgpu::Adapter) -> u32 {
    let msaa4 = |format| {
        adapter
            .get_texture_format_features(format)
            .flags
            .sample_count_supported(4)
    };
    if msaa4(COLOR_FORMAT) && msaa4(DEPTH_FORMAT) {
        4
    } else {
        1
    }
}

fn shader_module(device: &wgpu::Device, label: &str, wgsl: &'static str) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(wgsl.into()),
    })
}

/// The scene shader's uniform buffer ([`Globals`]) and its binding.
struct GlobalsBinding {
    layout: wgpu::BindGroupLayout,
    buffer: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
}

impl GlobalsBinding {
    fn new(device: &wgpu::Device) -> Self {
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("rins_globals_layout"),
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
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("rins_globals"),
            size: std::mem::size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("rins_globals_bind_group"),
            layout: &layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: buffer.as_entire_binding(),
            }],
        });
        Self {
            layout,
            buffer,
            bind_group,
        }
    }
}

/// The mesh pipeline (instanced, lit) and the line pipeline (unlit), into the offscreen target.
fn scene_pipelines(
    device: &wgpu::Device,
    globals_layout: &wgpu::BindGroupLayout,
    module: &wgpu::ShaderModule,
    sample_count: u32,
) -> [wgpu::RenderPipeline; 2] {
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("rins_scene_layout"),
        bind_group_layouts: &[Some(globals_layout)],
        immediate_size: 0,
    });
    // The meshes and the lines share the shader, the depth test and the offscreen target.
    let scene = |label, vertex_entry, fragment_entry, buffers, topology| {
        build_pipeline(
            device,
            &PipelineSpec {
                label,
                layout: &layout,
                module,
                vertex_entry,
                fragment_entry,
                buffers,
                topology,
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(true),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: sample_count,
                    mask: !0,
                    alpha_to_coverage_enabled: false,
                },
                target: wgpu::ColorTargetState {
                    format: COLOR_FORMAT,
                    blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                    write_mask: wgpu::ColorWrites::ALL,
                },
            },
        )
    };
    [
        scene(
            "rins_mesh_pipeline",
            "vs_mesh",
            "fs_mesh",
            &MESH_BUFFERS[..],
            wgpu::PrimitiveTopology::TriangleList,
        ),
        scene(
            "rins_line_pipeline",
            "vs_line",
            "fs_line",
            &LINE_BUFFERS[..],
            wgpu::PrimitiveTopology::LineList,
        ),
    ]
}

/// The blit's bindings: the resolved offscreen image and its sampler.
fn blit_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("rins_blit_layout"),
        entries: &[
            wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    multisampled: false,
                    sample_type: wgpu::TextureSampleType::Float { filterable: true },
                    view_dimension: wgpu::TextureViewDimension::D2,
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                count: None,
            },
        ],
    })
}

/// The pipeline that copies the offscreen image into egui's pass of `target_format`.
fn blit_pipeline(
    device: &wgpu::Device,
    blit_layout: &wgpu::BindGroupLayout,
    module: &wgpu::ShaderModule,
    target_format: wgpu::TextureFormat,
) -> wgpu::RenderPipeline {
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("rins_blit_pipeline_layout"),
        bind_group_layouts: &[Some(blit_layout)],
        immediate_size: 0,
    });
    build_pipeline(
        device,
        &PipelineSpec {
            label: "rins_blit_pipeline",
            layout: &layout,
            module,
            vertex_entry: "vs_blit",
            fragment_entry: if target_format.is_srgb() {
                "fs_blit_linear"
            } else {
                "fs_blit_gamma"
            },
            buffers: &[],
            topology: wgpu::PrimitiveTopology::TriangleList,
            depth_stencil: None,
            // egui's pass: eframe's default of no MSAA and no depth buffer, kept by
            // `run_native`.
            multisample: wgpu::MultisampleState::default(),
            target: wgpu::ColorTargetState {
                format: target_format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            },
        },
    )
}

/// Every mesh of [`MESH_KINDS`] in one vertex buffer, and each one's vertex range in it.
fn mesh_buffer(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
) -> (wgpu::Buffer, Vec<(MeshKind, Range<u32>)>) {
    let mut vertices: Vec<MeshVertex> = Vec::new();
    let mut mesh_ranges = Vec::new();
    for kind in MESH_KINDS {
        let start = vertices.len() as u32;
        vertices.extend(build_mesh(kind));
        mesh_ranges.push((kind, start..vertices.len() as u32));
    }
    let buffer = vertex_buffer(
        device,
        "rins_meshes",
        vertices.len() * std::mem::size_of::<MeshVertex>(),
    );
    // Written through the queue (not mapped at creation): the simplest path on every backend.
    queue.write_buffer(&buffer, 0, bytemuck::cast_slice(&vertices));
    (buffer, mesh_ranges)
}

/// What differs between the renderer's pipelines.
struct PipelineSpec<'a> {
    label: &'a str,
    layout: &'a wgpu::PipelineLayout,
    module: &'a wgpu::ShaderModule,
    vertex_entry: &'a str,
    fragment_entry: &'a str,
    buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
    topology: wgpu::PrimitiveTopology,
    depth_stencil: Option<wgpu::DepthStencilState>,
    multisample: wgpu::MultisampleState,
    target: wgpu::ColorTargetState,
}

/// A render pipeline with one colour target, no culling and default compilation options.
fn build_pipeline(device: &wgpu::Device, spec: &PipelineSpec<'_>) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(spec.label),
        layout: Some(spec.layout),
        vertex: wgpu::VertexState {
            module: spec.module,
            entry_point: Some(spec.vertex_entry),
            buffers: spec.buffers,
            compilation_options: wgpu::PipelineCompilationOptions::default(),
        },
        primitive: wgpu::PrimitiveState {
            topology: spec.topology,
            cull_mode: None,
            ..Default::default()
        },
        depth_stencil: spec.depth_stencil.clone(),
        multisample: spec.multisample,
        fragment: Some(wgpu::FragmentState {
            module: spec.module,
            entry_point: Some(spec.fragment_entry),
            targets: &[Some(spec.target.clone())],
            compilation_options: wgpu::PipelineCompilationOptions::default(),
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// A vertex buffer of `size_bytes`, written through the queue.
fn vertex_buffer(device: &wgpu::Device, label: &str, size_bytes: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: size_bytes as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

fn instance_buffer(device: &wgpu::Device, capacity: usize) -> wgpu::Buffer {
    vertex_buffer(
        device,
        "rins_instances",
        capacity * std::mem::size_of::<InstanceRaw>(),
    )
}

fn line_buffer(device: &wgpu::Device, capacity: usize) -> wgpu::Buffer {
    vertex_buffer(
        device,
        "rins_lines",
        capacity * std::mem::size_of::<LineVertex>(),
    )
}

fn mat4_cols(m: &Matrix4<f32>) -> [[f32; 4]; 4] {
    let mut out = [[0.0; 4]; 4];
    for (c, col) in out.iter_mut().enumerate() {
        for (r, v) in col.iter_mut().enumerate() {
            *v = m[(r, c)];
        }
    }
    out
}
