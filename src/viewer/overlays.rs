//! Teaching overlays drawn with gizmos: the ground grid, phase 1's best
//! merge of every active cell as an arrow, the bricks the last step made,
//! the selected brick, the weak points, the joints that use most of their
//! clutch, the current build step.

use super::render::{aspect, brick_center};
use super::view::{Selected, ShownSlice, ViewSettings};
use crate::automaton::CaClock;
use crate::brick::{ActiveLayer, BestMerge, BrickDims, GridPos, Occupancy, Placed};
use crate::connect::ConnectReport;
use crate::instruct::BuildPlan;
use crate::pipeline::PipelineRequest;
use crate::stability::StabilityReport;
use bevy::prelude::*;

/// How many of the most used joints are outlined.
const WEAKEST_OUTLINED: usize = 5;

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<LastChanges>()
        .add_systems(Update, (ground, arrows, (track_changes, outlines).chain()));
}

/// The bricks the last step made, kept until the next step (or pass, or
/// round) makes others, so they stay outlined while the run is paused,
/// whether the step ran whole (S) or phase by phase (P), its bricks made
/// in one frame and its count advanced in a later one.
#[derive(Resource, Debug, Default)]
struct LastChanges {
    bricks: Vec<Entity>,
    /// The automaton's step that made them (the step count before it).
    step: u64,
    /// The step count at the end of the last frame.
    seen: u64,
}

impl LastChanges {
    /// This frame: `new` bricks were made, and the step count went from
    /// `self.seen` to `step`. Bricks belong to the step in progress when
    /// the frame began; a step that ends having made none clears them.
    fn update(&mut self, new: Vec<Entity>, step: u64) {
        if !new.is_empty() {
            self.bricks = new;
            self.step = self.seen;
        } else if step != self.seen && self.seen != self.step {
            self.bricks.clear();
            self.step = self.seen;
        }
        self.seen = step;
    }
}

fn track_changes(
    placed: Query<Entity, Placed>,
    clock: Option<Res<CaClock>>,
    mut last: ResMut<LastChanges>,
) {
    let step = clock.map_or(0, |c| c.total_steps);
    last.update(placed.iter().collect(), step);
}

/// Whether a brick is in the layers shown.
fn in_slice(slice: &ShownSlice, pos: IVec3, dims: UVec3) -> bool {
    slice.slice.shows(pos.y, pos.y + dims.y as i32 - 1)
}

fn outline(gizmos: &mut Gizmos, pos: IVec3, dims: UVec3, a: f32, color: Color) {
    let size = Vec3::new(dims.x as f32, dims.y as f32 * a, dims.z as f32) + Vec3::splat(0.04);
    gizmos.cube(
        Transform::from_translation(brick_center(pos, dims, a)).with_scale(size),
        color,
    );
}

fn ground(mut gizmos: Gizmos, occupancy: Option<Res<Occupancy>>) {
    let dims = occupancy.map_or(UVec3::splat(16), |o| o.dims());
    let cells = UVec2::new(dims.x + 4, dims.z + 4);
    let centre = Vec3::new(dims.x as f32 * 0.5, 0.0, dims.z as f32 * 0.5);
    gizmos.grid(
        Isometry3d::new(centre, Quat::from_rotation_x(std::f32::consts::FRAC_PI_2)),
        cells,
        Vec2::ONE,
        Color::srgba(0.6, 0.6, 0.6, 0.35),
    );
}

fn arrows(
    view: Res<ViewSettings>,
    slice: Res<ShownSlice>,
    request: Res<PipelineRequest>,
    cells: Query<(&GridPos, &BrickDims, &BestMerge), With<ActiveLayer>>,
    mut gizmos: Gizmos,
) {
    if !view.show_arrows {
        return;
    }
    let a = aspect(&request);
    for (pos, dims, best) in &cells {
        if let Some(target) = best.0
            && in_slice(&slice, pos.0, dims.0)
        {
            let from =
                brick_center(pos.0, dims.0, a) + Vec3::Y * (dims.0.y as f32 * a * 0.5 + 0.05);
            let t = target.as_vec3() + Vec3::splat(0.5);
            let to = Vec3::new(t.x, from.y, t.z);
            gizmos.arrow(from, from.lerp(to, 0.8), Color::srgb(1.0, 0.85, 0.1));
        }
    }
}

fn outlines(
    view: Res<ViewSettings>,
    slice: Res<ShownSlice>,
    request: Res<PipelineRequest>,
    selected: Res<Selected>,
    last: Res<LastChanges>,
    bricks: Query<(&GridPos, &BrickDims)>,
    connect: Option<Res<ConnectReport>>,
    stability: Option<Res<StabilityReport>>,
    plan: Option<Res<BuildPlan>>,
    mut gizmos: Gizmos,
) {
    let a = aspect(&request);
    if view.show_changes && view.voxel_stage.is_none() {
        for (pos, dims) in last.bricks.iter().filter_map(|&e| bricks.get(e).ok()) {
            if in_slice(&slice, pos.0, dims.0) {
                outline(&mut gizmos, pos.0, dims.0, a, Color::srgb(1.0, 1.0, 1.0));
            }
        }
    }
    if let Some((pos, dims)) = selected.0.and_then(|e| bricks.get(e).ok()) {
        outline(&mut gizmos, pos.0, dims.0, a, Color::srgb(0.1, 1.0, 0.3));
    }
    if view.show_weak_points
        && let Some(report) = connect
    {
        for b in &report.weak_points {
            outline(&mut gizmos, b.pos, b.dims, a, Color::srgb(1.0, 0.2, 0.8));
        }
    }
    // The bricks above the joints that use the most of their clutch: red
    // over capacity, yellow otherwise.
    if view.show_weak_joints
        && let Some(report) = stability
        && let Some(analysis) = &report.analysis
    {
        for (j, b) in analysis
            .weakest(WEAKEST_OUTLINED)
            .iter()
            .zip(report.weakest_bricks(WEAKEST_OUTLINED))
        {
            let color = if crate::stability::over_capacity(j.utilisation) {
                Color::srgb(1.0, 0.1, 0.1)
            } else {
                Color::srgb(1.0, 0.9, 0.2)
            };
            outline(&mut gizmos, b.pos, b.dims, a, color);
        }
    }
    if let (Some(plan), Some(s)) = (plan, view.build_step)
        && let Some(step) = plan.order.steps.get(s)
    {
        for &i in &step.bricks {
            let b = plan.layout.bricks[i];
            outline(&mut gizmos, b.pos, b.dims, a, Color::srgb(1.0, 0.6, 0.0));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_steps_bricks_stay_outlined_whether_it_ran_whole_or_phase_by_phase() {
        let brick = Entity::from_raw_u32(7).unwrap();
        // S: the step makes a brick and ends in one frame.
        let mut whole = LastChanges::default();
        whole.update(vec![brick], 1);
        whole.update(Vec::new(), 1);
        assert_eq!(whole.bricks, [brick]);
        // P: the merge phase makes it, the advance phase ends the step a
        // frame later; the outline stays.
        let mut phases = LastChanges::default();
        phases.update(vec![brick], 0);
        phases.update(Vec::new(), 0);
        phases.update(Vec::new(), 1);
        assert_eq!(phases.bricks, [brick]);
        // The next step makes nothing: the outline goes, either way.
        whole.update(Vec::new(), 2);
        phases.update(Vec::new(), 2);
        assert!(whole.bricks.is_empty() && phases.bricks.is_empty());
    }
}
