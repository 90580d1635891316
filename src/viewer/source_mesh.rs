//! The source mesh as a translucent overlay over the bricks, to compare the
//! sculpture with what it was made from.

use super::render::aspect;
use super::view::ViewSettings;
use crate::input::{self, ModelInput};
use crate::mesh::to_y_up;
use crate::pipeline::{PipelineRequest, VoxelData};
use bevy::asset::RenderAssetUsages;
use bevy::mesh::PrimitiveTopology;
use bevy::prelude::*;

#[derive(Component)]
struct SourceOverlay;

pub(super) fn plugin(app: &mut App) {
    app.add_systems(Update, show_source);
}

fn show_source(
    mut commands: Commands,
    view: Res<ViewSettings>,
    request: Res<PipelineRequest>,
    data: Res<VoxelData>,
    overlay: Query<Entity, With<SourceOverlay>>,
    mut shown: Local<Option<(std::path::PathBuf, glam::DVec3)>>,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<StandardMaterial>>,
) {
    let spec = data.voxelized.as_ref().map(|v| v.spec);
    let want = match (view.show_source, spec) {
        (true, Some(spec)) => Some((request.input.clone(), spec.origin)),
        _ => None,
    };
    if want == *shown {
        return;
    }
    *shown = want.clone();
    for e in &overlay {
        commands.entity(e).despawn();
    }
    let (Some(_), Some(spec)) = (want, spec) else {
        return;
    };
    // Voxel inputs have no mesh to show.
    let Ok(ModelInput::Mesh(mut mesh, native)) =
        input::load(&request.input, input::LoadOptions::of(&request.settings))
    else {
        return;
    };
    to_y_up(&mut mesh, data.stats.up.unwrap_or(native));
    let a = aspect(&request);
    let positions: Vec<[f32; 3]> = (0..mesh.triangles.len())
        .flat_map(|i| mesh.triangle(i))
        .map(|p| {
            let g = spec.to_grid(p).as_vec3();
            [g.x, g.y * a, g.z]
        })
        .collect();
    let render_mesh = Mesh::new(
        PrimitiveTopology::TriangleList,
        RenderAssetUsages::default(),
    )
    .with_inserted_attribute(Mesh::ATTRIBUTE_POSITION, positions)
    .with_computed_flat_normals();
    commands.spawn((
        SourceOverlay,
        Mesh3d(meshes.add(render_mesh)),
        MeshMaterial3d(materials.add(StandardMaterial {
            base_color: Color::srgba(0.35, 0.65, 1.0, 0.3),
            alpha_mode: AlphaMode::Blend,
            double_sided: true,
            cull_mode: None,
            ..default()
        })),
        Transform::IDENTITY,
    ));
}
