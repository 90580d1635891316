//! An orbit camera: drag to rotate, right- or middle-drag to pan, scroll to
//! zoom. It frames each new model, and while the automaton runs with
//! "follow the active layer" on, rises to each new layer.

use super::panel_rects::{PanelRects, pointer_over_ui};
use super::view::ShownSlice;
use crate::brick::Occupancy;
use crate::pipeline::PipelineRequest;
use bevy::input::mouse::{AccumulatedMouseMotion, AccumulatedMouseScroll};
use bevy::prelude::*;

#[derive(Component, Debug, Clone)]
pub struct OrbitCamera {
    pub focus: Vec3,
    pub radius: f32,
    pub yaw: f32,
    pub pitch: f32,
    /// Grid dims the camera last framed.
    framed: UVec3,
    /// The active layer it last rose to.
    framed_layer: i32,
}

pub(super) fn plugin(app: &mut App) {
    app.add_systems(Startup, spawn_camera)
        .add_systems(Update, (frame_model, orbit).chain());
}

fn spawn_camera(mut commands: Commands) {
    commands.spawn((
        Camera3d::default(),
        bevy::core_pipeline::tonemapping::Tonemapping::None,
        Transform::from_xyz(30.0, 30.0, 30.0).looking_at(Vec3::ZERO, Vec3::Y),
        OrbitCamera {
            focus: Vec3::ZERO,
            radius: 50.0,
            yaw: 0.8,
            pitch: 0.5,
            framed: UVec3::ZERO,
            framed_layer: -1,
        },
    ));
    commands.spawn((
        DirectionalLight {
            illuminance: 3500.0,
            ..default()
        },
        Transform::from_xyz(-1.0, 3.0, 2.0).looking_at(Vec3::ZERO, Vec3::Y),
    ));
    commands.insert_resource(GlobalAmbientLight {
        brightness: 250.0,
        ..default()
    });
}

fn frame_model(
    occupancy: Option<Res<Occupancy>>,
    request: Res<PipelineRequest>,
    slice: Res<ShownSlice>,
    mut cams: Query<&mut OrbitCamera>,
) {
    let Some(occupancy) = occupancy else { return };
    let dims = occupancy.dims();
    let aspect = super::render::aspect(&request);
    for mut cam in &mut cams {
        if cam.framed != dims {
            cam.framed = dims;
            cam.framed_layer = -1;
            let size = Vec3::new(dims.x as f32, dims.y as f32 * aspect, dims.z as f32);
            cam.focus = size * 0.5;
            cam.radius = size.length() * 1.3 + 4.0;
        }
        // Following the active layer, the view centres on its height; the
        // user's own pans and turns stay until the next layer.
        if let Some(layer) = slice.followed
            && layer != cam.framed_layer
        {
            cam.framed_layer = layer;
            cam.focus.y = (layer as f32 + 0.5) * aspect;
        }
    }
}

fn orbit(
    buttons: Res<ButtonInput<MouseButton>>,
    motion: Res<AccumulatedMouseMotion>,
    scroll: Res<AccumulatedMouseScroll>,
    mut egui: bevy_egui::EguiContexts,
    panels: Res<PanelRects>,
    mut cams: Query<(&mut OrbitCamera, &mut Transform)>,
) {
    let over_ui = egui
        .ctx_mut()
        .is_ok_and(|ctx| pointer_over_ui(ctx, &panels));
    for (mut cam, mut transform) in &mut cams {
        if !over_ui {
            let d = motion.delta;
            if buttons.pressed(MouseButton::Left) {
                cam.yaw -= d.x * 0.008;
                cam.pitch = (cam.pitch + d.y * 0.008).clamp(-1.5, 1.5);
            } else if buttons.pressed(MouseButton::Right) || buttons.pressed(MouseButton::Middle) {
                let right = transform.right();
                let up = transform.up();
                let k = cam.radius * 0.0015;
                cam.focus += (-right * d.x + up * d.y) * k;
            }
            if scroll.delta.y != 0.0 {
                cam.radius = (cam.radius * (1.0 - scroll.delta.y * 0.1)).clamp(2.0, 2000.0);
            }
        }
        let offset = Vec3::new(
            cam.radius * cam.pitch.cos() * cam.yaw.sin(),
            cam.radius * cam.pitch.sin(),
            cam.radius * cam.pitch.cos() * cam.yaw.cos(),
        );
        *transform = Transform::from_translation(cam.focus + offset).looking_at(cam.focus, Vec3::Y);
    }
}
