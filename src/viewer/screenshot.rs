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
}

impl ScreenshotPlan {
    pub fn new(path: PathBuf, frames: u32) -> Self {
        Self {
            path,
            frames,
            frame: 0,
            requested: false,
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
) {
    plan.frame += 1;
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
        exit.write(AppExit::Success);
    }
}
