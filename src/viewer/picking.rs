//! Clicking a brick selects it: the ray under the cursor walks the voxel
//! grid cell by cell (Amanatides & Woo) until it meets a voxel the pointer
//! matrix knows. No mesh picking needed: the grid is the truth.

use super::panel_rects::{PanelRects, pointer_over_ui};
use super::render::aspect;
use super::view::Selected;
use crate::brick::{GridPos, Occupancy};
use crate::pipeline::PipelineRequest;
use bevy::prelude::*;
use bevy::window::PrimaryWindow;

pub(super) fn plugin(app: &mut App) {
    app.add_systems(Update, pick);
}

/// The first cell of `occupancy` hit by the ray `origin + t·dir` in grid
/// units (y already divided by the aspect) whose brick is `shown` (bricks
/// sliced away are not picked).
pub fn first_hit(
    occupancy: &Occupancy,
    origin: Vec3,
    dir: Vec3,
    shown: impl Fn(Entity) -> bool,
) -> Option<Entity> {
    let dims = occupancy.dims().as_vec3();
    // Enter the grid's box first.
    let inv = dir.recip();
    let t0 = (Vec3::ZERO - origin) * inv;
    let t1 = (dims - origin) * inv;
    let t_enter = t0.min(t1).max_element().max(0.0);
    let t_exit = t0.max(t1).min_element();
    if t_enter > t_exit {
        return None;
    }
    let p = origin + dir * (t_enter + 1e-4);
    let mut cell = p.floor().as_ivec3();
    let step = dir.signum().as_ivec3();
    // Ray parameter (from p) at the next cell boundary along each axis.
    let next = |a: usize| {
        if dir[a] == 0.0 {
            f32::INFINITY
        } else {
            (cell[a] as f32 + if dir[a] > 0.0 { 1.0 } else { 0.0 } - p[a]) * inv[a]
        }
    };
    let mut t_max = Vec3::new(next(0), next(1), next(2));
    let t_delta = inv.abs();
    for _ in 0..(dims.x + dims.y + dims.z) as usize * 2 + 3 {
        if let Some(e) = occupancy.get(cell)
            && shown(e)
        {
            return Some(e);
        }
        let axis = if t_max.x < t_max.y && t_max.x < t_max.z {
            0
        } else if t_max.y < t_max.z {
            1
        } else {
            2
        };
        cell[axis] += step[axis];
        t_max[axis] += t_delta[axis];
        if cell[axis] < -1 || cell[axis] > dims[axis] as i32 {
            return None;
        }
    }
    None
}

fn pick(
    buttons: Res<ButtonInput<MouseButton>>,
    windows: Query<&Window, With<PrimaryWindow>>,
    cameras: Query<(&Camera, &GlobalTransform)>,
    occupancy: Option<Res<Occupancy>>,
    bricks: Query<&Visibility, With<GridPos>>,
    request: Res<PipelineRequest>,
    mut egui: bevy_egui::EguiContexts,
    panels: Res<PanelRects>,
    mut selected: ResMut<Selected>,
    mut press: Local<Option<Vec2>>,
) {
    let Ok(window) = windows.single() else { return };
    let cursor = window.cursor_position();
    if buttons.just_pressed(MouseButton::Left) {
        *press = cursor;
    }
    if !buttons.just_released(MouseButton::Left) {
        return;
    }
    let (Some(start), Some(end)) = (press.take(), cursor) else {
        return;
    };
    if start.distance(end) > 4.0 || egui.ctx_mut().is_ok_and(|c| pointer_over_ui(c, &panels)) {
        return; // a drag rotates, it does not select
    }
    let (Some(occupancy), Ok((camera, transform))) = (occupancy, cameras.single()) else {
        return;
    };
    let Ok(ray) = camera.viewport_to_world(transform, end) else {
        return;
    };
    let a = aspect(&request);
    let to_grid = Vec3::new(1.0, 1.0 / a, 1.0);
    let shown = |e: Entity| bricks.get(e).is_ok_and(|v| *v != Visibility::Hidden);
    selected.0 = first_hit(
        &occupancy,
        ray.origin * to_grid,
        *ray.direction * to_grid,
        shown,
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brick::{Brick, BrickColor};

    #[test]
    fn the_ray_stops_at_the_first_occupied_cell() {
        let mut world = World::new();
        let (near, far) = (world.spawn_empty().id(), world.spawn_empty().id());
        let mut occ = Occupancy::new(UVec3::new(8, 2, 3));
        let unit = |x| Brick::unit(IVec3::new(x, 1, 1), BrickColor::Wildcard);
        occ.place(&unit(5), far);
        occ.place(&unit(3), near);
        let all = |_| true;
        // From the left, along +x through the middle of row (y 1, z 1).
        assert_eq!(
            first_hit(&occ, Vec3::new(-4.0, 1.5, 1.5), Vec3::X, all),
            Some(near)
        );
        // From the right, along −x.
        assert_eq!(
            first_hit(&occ, Vec3::new(12.0, 1.5, 1.5), -Vec3::X, all),
            Some(far)
        );
        // A diagonal ray from above that misses both.
        assert_eq!(
            first_hit(
                &occ,
                Vec3::new(0.5, 5.0, 0.5),
                Vec3::new(0.3, -1.0, 0.0).normalize(),
                all
            ),
            None
        );
        // Straight down onto the near one.
        assert_eq!(
            first_hit(&occ, Vec3::new(3.5, 9.0, 1.5), -Vec3::Y, all),
            Some(near)
        );
        // With the near one sliced away, the ray goes on to the far one.
        assert_eq!(
            first_hit(&occ, Vec3::new(-4.0, 1.5, 1.5), Vec3::X, |e| e != near),
            Some(far)
        );
    }
}
