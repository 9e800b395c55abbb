//! The canvas renderer: a wgpu pipeline of the project's own, drawn inside
//! egui through a paint callback.
//!
//! It consumes plain geometry ([`Scene`]: thick segments and discs in world
//! metres with colours) and a view (the world rectangle to show); it knows
//! nothing of rings, wings or the solver. Where no wgpu device is available
//! (a GL backend) the same scene is drawn with egui's painter.

mod svg;

pub use svg::svg;

use eframe::egui::{self, Color32, Pos2, Rect};
use eframe::egui_wgpu::{self, wgpu};

/// A thick straight segment, world coordinates (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Start, m.
    pub a: [f64; 2],
    /// End, m.
    pub b: [f64; 2],
    /// Width on screen, points.
    pub width: f32,
    /// Colour.
    pub color: Color32,
}

/// A filled disc, world coordinates (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    /// Centre, m.
    pub centre: [f64; 2],
    /// Radius on screen, points.
    pub radius: f32,
    /// Colour.
    pub color: Color32,
}

/// Everything the canvas draws, back to front: segments, then discs.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scene {
    /// Thick segments.
    pub segments: Vec<Segment>,
    /// Discs.
    pub discs: Vec<Disc>,
}

/// Maps world metres to screen points: a uniform scale about a centre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// The screen rectangle, points.
    pub rect: Rect,
    /// World point at the rectangle's centre, m.
    pub centre: [f64; 2],
    /// Screen points per metre.
    pub points_per_metre: f64,
}

impl View {
    /// Screen position of a world point (y up in the world, down on screen).
    pub fn to_screen(&self, p: [f64; 2]) -> Pos2 {
        let c = self.rect.center();
        Pos2::new(
            c.x + ((p[0] - self.centre[0]) * self.points_per_metre) as f32,
            c.y - ((p[1] - self.centre[1]) * self.points_per_metre) as f32,
        )
    }

    /// World position of a screen point.
    pub fn to_world(&self, p: Pos2) -> [f64; 2] {
        let c = self.rect.center();
        [
            self.centre[0] + f64::from(p.x - c.x) / self.points_per_metre,
            self.centre[1] - f64::from(p.y - c.y) / self.points_per_metre,
        ]
    }
}

#[repr(C)]
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Vertex {
    position: [f32; 2],
    color: [f32; 4],
}

/// Triangulates the scene into clip-space vertices for `view`.
fn triangulate(scene: &Scene, view: &View) -> Vec<Vertex> {
    let rect = view.rect;
    let clip = |p: Pos2| -> [f32; 2] {
        [
            2.0 * (p.x - rect.min.x) / rect.width().max(1.0) - 1.0,
            1.0 - 2.0 * (p.y - rect.min.y) / rect.height().max(1.0),
        ]
    };
    let rgba = |c: Color32| -> [f32; 4] {
        let [r, g, b, a] = c.to_array();
        [r, g, b, a].map(|v| f32::from(v) / 255.0)
    };
    let mut out = Vec::with_capacity(6 * scene.segments.len() + 48 * scene.discs.len());
    for s in &scene.segments {
        let (a, b) = (view.to_screen(s.a), view.to_screen(s.b));
        let d = b - a;
        let len = d.length();
        if len <= f32::EPSILON {
            continue;
        }
        let n = egui::vec2(-d.y, d.x) / len * (0.5 * s.width);
        let color = rgba(s.color);
        let quad = [a + n, a - n, b - n, a + n, b - n, b + n];
        out.extend(quad.iter().map(|&p| Vertex {
            position: clip(p),
            color,
        }));
    }
    for d in &scene.discs {
        let c = view.to_screen(d.centre);
        let color = rgba(d.color);
        let k = 16;
        for i in 0..k {
            let t0 = std::f32::consts::TAU * i as f32 / k as f32;
            let t1 = std::f32::consts::TAU * (i + 1) as f32 / k as f32;
            for p in [
                c,
                c + d.radius * egui::vec2(t0.cos(), t0.sin()),
                c + d.radius * egui::vec2(t1.cos(), t1.sin()),
            ] {
                out.push(Vertex {
                    position: clip(p),
                    color,
                });
            }
        }
    }
    out
}

/// The pipeline and vertex buffer, kept in egui-wgpu's callback resources.
struct CanvasResources {
    pipeline: wgpu::RenderPipeline,
    vertices: wgpu::Buffer,
    capacity: u64,
    count: u32,
}

/// Creates the canvas pipeline for `render_state` and stores it in its
/// callback resources. Call once at start-up.
pub fn install(render_state: &egui_wgpu::RenderState) {
    let device = &render_state.device;
    let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("ringwing canvas"),
        source: wgpu::ShaderSource::Wgsl(include_str!("scene.wgsl").into()),
    });
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("ringwing canvas"),
        bind_group_layouts: &[],
        immediate_size: 0,
    });
    let attributes = wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x4];
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("ringwing canvas"),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module: &shader,
            entry_point: Some("vs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<Vertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &attributes,
            })],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: &shader,
            entry_point: Some("fs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: render_state.target_format,
                blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    });
    let capacity = 4096 * std::mem::size_of::<Vertex>() as u64;
    let vertices = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("ringwing canvas vertices"),
        size: capacity,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(CanvasResources {
            pipeline,
            vertices,
            capacity,
            count: 0,
        });
}

struct CanvasCallback {
    vertices: Vec<Vertex>,
}

impl egui_wgpu::CallbackTrait for CanvasCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(res) = resources.get_mut::<CanvasResources>() else {
            return Vec::new();
        };
        let bytes: &[u8] = bytemuck::cast_slice(&self.vertices);
        let needed = bytes.len() as u64;
        if needed > res.capacity {
            res.capacity = needed.next_power_of_two();
            res.vertices = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("ringwing canvas vertices"),
                size: res.capacity,
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
        }
        if needed > 0 {
            queue.write_buffer(&res.vertices, 0, bytes);
        }
        res.count = self.vertices.len() as u32;
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(res) = resources.get::<CanvasResources>() else {
            return;
        };
        if res.count == 0 {
            return;
        }
        render_pass.set_pipeline(&res.pipeline);
        render_pass.set_vertex_buffer(0, res.vertices.slice(..));
        render_pass.draw(0..res.count, 0..1);
    }
}

/// Draws `scene` in `view.rect`: with the wgpu pipeline when `wgpu` is true
/// (after [`install`]), else with egui's painter.
pub fn paint(painter: &egui::Painter, scene: &Scene, view: &View, wgpu: bool) {
    if wgpu {
        let callback = CanvasCallback {
            vertices: triangulate(scene, view),
        };
        painter.add(egui_wgpu::Callback::new_paint_callback(view.rect, callback));
        return;
    }
    for s in &scene.segments {
        painter.line_segment(
            [view.to_screen(s.a), view.to_screen(s.b)],
            egui::Stroke::new(s.width, s.color),
        );
    }
    for d in &scene.discs {
        painter.circle_filled(view.to_screen(d.centre), d.radius, d.color);
    }
}
