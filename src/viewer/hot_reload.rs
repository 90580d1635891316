//! The config file is watched: saving it in an editor reruns the pipeline
//! with it; a broken file shows its error and the last good config stays.

use super::config_edit::ConfigEditor;
use crate::pipeline::{PipelineRequest, restart};
use bevy::prelude::*;
use std::path::PathBuf;
use std::time::SystemTime;

/// The config file being watched and when it last changed.
#[derive(Resource, Debug, Clone)]
pub struct WatchedConfig {
    pub path: Option<PathBuf>,
    modified: Option<SystemTime>,
    since: f32,
}

impl WatchedConfig {
    pub fn new(path: Option<PathBuf>) -> Self {
        let modified = path
            .as_ref()
            .and_then(|p| std::fs::metadata(p).and_then(|m| m.modified()).ok());
        Self {
            path,
            modified,
            since: 0.0,
        }
    }
}

pub(super) fn plugin(app: &mut App) {
    app.add_systems(Update, watch);
}

fn watch(world: &mut World) {
    let dt = world.resource::<Time>().delta_secs();
    let mut watched = world.resource_mut::<WatchedConfig>();
    watched.since += dt;
    if watched.since < 0.5 {
        return;
    }
    watched.since = 0.0;
    let Some(path) = watched.path.clone() else {
        return;
    };
    let modified = std::fs::metadata(&path).and_then(|m| m.modified()).ok();
    if modified == watched.modified {
        return;
    }
    watched.modified = modified;
    let reloaded = world.resource_mut::<ConfigEditor>().reload(&path);
    if let Some(settings) = reloaded {
        let input = world.resource::<PipelineRequest>().input.clone();
        restart(world, PipelineRequest { input, settings });
    }
}
