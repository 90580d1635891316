//! Showing a voxel stage instead of the bricks, to compare the ray, box,
//! solid box and hybrid grids (the seed's Figures 3.7, 3.12 and 3.13).

use super::render::{BrickAssets, aspect};
use super::view::{ViewSettings, VoxelStageView};
use crate::pipeline::{PipelineRequest, VoxelData};
use bevy::prelude::*;

/// Marks the cubes of the voxel view.
#[derive(Component)]
struct VoxelCube;

pub(super) fn plugin(app: &mut App) {
    app.add_systems(Update, show_stage);
}

fn show_stage(
    mut commands: Commands,
    view: Res<ViewSettings>,
    data: Res<VoxelData>,
    request: Res<PipelineRequest>,
    cubes: Query<Entity, With<VoxelCube>>,
    mut shown: Local<Option<(VoxelStageView, usize)>>,
    mut assets: ResMut<BrickAssets>,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<StandardMaterial>>,
) {
    let grid = view.voxel_stage.and_then(|stage| {
        let v = data.voxelized.as_ref()?;
        let g = match stage {
            VoxelStageView::Ray => v.ray.as_ref(),
            VoxelStageView::BoxShell => v.box_shell.as_ref(),
            VoxelStageView::SolidBox => v.solid_box.as_ref(),
            VoxelStageView::Hybrid => Some(&v.solid),
            VoxelStageView::Hollow => data.preprocessed.as_ref().map(|p| &p.hollow),
        }?;
        Some((stage, g))
    });
    let key = grid.map(|(s, g)| (s, g.count()));
    if key == *shown {
        return;
    }
    *shown = key;
    for e in &cubes {
        commands.entity(e).despawn();
    }
    let Some((stage, grid)) = grid else { return };
    let a = aspect(&request);
    let mesh = assets.mesh(UVec3::ONE, a, &mut meshes);
    let rgb = match stage {
        VoxelStageView::Ray => [70, 140, 230],
        VoxelStageView::BoxShell => [230, 120, 60],
        VoxelStageView::SolidBox => [220, 170, 60],
        VoxelStageView::Hybrid => [90, 190, 110],
        VoxelStageView::Hollow => [170, 170, 170],
    };
    let material = assets.material(rgb, &mut materials);
    for c in grid.occupied() {
        let centre = super::render::brick_center(c.as_ivec3(), UVec3::ONE, a);
        commands.spawn((
            VoxelCube,
            Mesh3d(mesh.clone()),
            MeshMaterial3d(material.clone()),
            Transform::from_translation(centre),
        ));
    }
}
