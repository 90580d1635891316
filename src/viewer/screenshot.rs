//! `view --screenshot OUT.png --frames N`: run N frames, save the window,
//! exit. This is how the viewer is tested as a person would see it.

use bevy::prelude::*;
use bevy::render::view::screenshot::{Screenshot, save_to_disk};
use std::path::PathBuf;

#[derive(Resource, Debug, Clone)]
pub struct ScreenshotPlan {
    pub path: PathBuf,
    pub frames: u32,
    frame: u32,
    requested: bool,
    /// CPU time of each frame's update, for the report at exit.
    frame_seconds: Vec<f32>,
}

impl ScreenshotPlan {
    pub fn new(path: PathBuf, frames: u32) -> Self {
        Self {
            path,
            frames,
            frame: 0,
            requested: false,
            frame_seconds: Vec::new(),
        }
    }
}

pub(super) fn plugin(app: &mut App) {
    app.add_systems(Last, shoot.run_if(resource_exists::<ScreenshotPlan>));
}

fn shoot(
    mut commands: Commands,
    mut plan: ResMut<ScreenshotPlan>,
    mut exit: MessageWriter<AppExit>,
    time: Res<Time<Real>>,
    bricks: Query<(), With<crate::brick::GridPos>>,
) {
    plan.frame += 1;
    let dt = time.delta_secs();
    plan.frame_seconds.push(dt);
    if plan.frame == plan.frames && !plan.requested {
        plan.requested = true;
        let _ = std::fs::remove_file(&plan.path);
        commands
            .spawn(Screenshot::primary_window())
            .observe(save_to_disk(plan.path.clone()));
    }
    // The capture is written a few frames later; wait for the file, give up
    // after a generous number of frames.
    if plan.requested && (plan.path.exists() || plan.frame > plan.frames + 600) {
        // Frame times after the run settled (the last half), for the record.
        let tail = &plan.frame_seconds[plan.frame_seconds.len() / 2..];
        let mean = tail.iter().sum::<f32>() / tail.len().max(1) as f32;
        use std::io::Write;
        let _ = writeln!(
            std::io::stdout().lock(),
            "screenshot {}: {} frames, {} bricks, mean frame time {:.1} ms over the last {}",
            plan.path.display(),
            plan.frame,
            bricks.iter().len(),
            mean * 1e3,
            tail.len()
        );
        exit.write(AppExit::Success);
    }
}
