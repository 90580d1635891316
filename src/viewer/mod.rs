//! The live viewer (feature `viewer`): watch the automaton evolve, step it
//! phase by phase, inspect any brick, edit the RON config and rerun.
//!
//! It drives the very same plugins and schedule as the headless run; the
//! playback only decides how many time steps (or which phase) run per
//! frame, and holds the one-pass-per-frame stages while paused.

mod camera;
mod color_mode;
mod config_edit;
mod export;
mod history;
mod hot_reload;
mod info;
mod overlays;
mod panel_rects;
mod panels;
mod picking;
mod playback;
mod render;
mod run_summary;
mod screenshot;
mod source_mesh;
mod step_back;
mod view;
mod voxel_view;

pub use info::samples_dir;
pub use playback::{PlayCommand, Playback};

use crate::config::Settings;
use crate::pipeline::{LegolizerPlugin, PipelineRequest, PipelineState, restart};
use bevy::prelude::*;
use bevy::window::FileDragAndDrop;
use std::path::PathBuf;
use std::process::ExitCode;

/// How the viewer starts.
pub struct ViewerOptions {
    pub input: PathBuf,
    pub settings: Settings,
    /// The config file to watch, if one was given.
    pub config_path: Option<PathBuf>,
    /// Save a screenshot after this many frames and exit.
    pub screenshot: Option<(PathBuf, u32)>,
    /// Draw the source mesh over the bricks from the start.
    pub overlay: bool,
    /// Start paused before the optimizer's first step.
    pub paused: bool,
    /// Time steps to run, paused, once the optimizer starts.
    pub steps: u32,
}

pub fn run(options: ViewerOptions) -> ExitCode {
    let mut app = App::new();
    app.add_plugins(DefaultPlugins.set(WindowPlugin {
        primary_window: Some(Window {
            title: "Legolizer".into(),
            resolution: (1280, 720).into(),
            ..default()
        }),
        ..default()
    }))
    .add_plugins(bevy_egui::EguiPlugin::default())
    .add_plugins(LegolizerPlugin)
    .insert_resource(ClearColor(Color::srgb(0.12, 0.13, 0.15)))
    .insert_resource(PipelineRequest {
        input: options.input,
        settings: options.settings.clone(),
    })
    .insert_resource(config_edit::ConfigEditor::new(options.settings))
    .insert_resource(hot_reload::WatchedConfig::new(options.config_path))
    .add_plugins((
        view::plugin,
        playback::plugin,
        render::plugin,
        camera::plugin,
        picking::plugin,
        overlays::plugin,
        history::plugin,
        panels::plugin,
        run_summary::plugin,
        hot_reload::plugin,
        voxel_view::plugin,
        source_mesh::plugin,
        screenshot::plugin,
    ))
    .add_systems(Update, load_dropped_file);
    app.world_mut()
        .resource_mut::<view::ViewSettings>()
        .show_source = options.overlay;
    app.world_mut().resource_mut::<Playback>().playing = !options.paused;
    app.insert_resource(StartSteps(options.steps))
        .add_systems(OnEnter(PipelineState::Optimize), run_start_steps);
    if let Some((path, frames)) = options.screenshot {
        app.insert_resource(screenshot::ScreenshotPlan::new(path, frames));
        // A screenshot run shows the finished sculpture, as fast as it
        // goes; a paused one, step 0.
        if !options.paused {
            app.world_mut()
                .resource_mut::<Playback>()
                .command(PlayCommand::ToEnd);
        }
    }
    match app.run() {
        AppExit::Success => ExitCode::SUCCESS,
        AppExit::Error(_) => ExitCode::FAILURE,
    }
}

/// Time steps the command line asked for before the viewer pauses.
#[derive(Resource)]
struct StartSteps(u32);

/// Queues the asked-for steps on the first run's optimizer, one a frame.
fn run_start_steps(mut start: ResMut<StartSteps>, mut playback: ResMut<Playback>) {
    for _ in 0..std::mem::take(&mut start.0) {
        playback.command(PlayCommand::Step);
    }
}

/// A model file dropped on the window is loaded with the current settings.
fn load_dropped_file(world: &mut World) {
    let dropped: Vec<PathBuf> = world
        .resource_mut::<Messages<FileDragAndDrop>>()
        .drain()
        .filter_map(|m| match m {
            FileDragAndDrop::DroppedFile { path_buf, .. } => Some(path_buf),
            _ => None,
        })
        .collect();
    if let Some(path) = dropped.into_iter().last() {
        let settings = world.resource::<PipelineRequest>().settings.clone();
        restart(
            world,
            PipelineRequest {
                input: path,
                settings,
            },
        );
    }
}
