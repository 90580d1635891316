//! The load, voxelize and preprocess stages: each runs its plain function
//! once and moves the state on.

use super::{PipelineFailure, PipelineRequest, PipelineState, RunTimes, VoxelData};
use crate::config::Vertical;
use crate::input::{self, ModelInput};
use crate::paint::PaintSource;
use crate::prepare::{orient, preprocess_grounded, stand, voxelize_input};
use crate::run_state::StageError;
use bevy::prelude::*;
use std::time::Instant;

/// The loaded input, from the load stage to the preprocess stage (which
/// voxelizes it again on another side when it would tip).
#[derive(Resource)]
struct Loaded(ModelInput);

pub(super) fn plugin(app: &mut App) {
    app.add_systems(
        Update,
        (
            load.run_if(in_state(PipelineState::Load)),
            voxelize.run_if(in_state(PipelineState::Voxelize)),
            preprocess.run_if(in_state(PipelineState::Preprocess)),
        ),
    );
}

fn fail(commands: &mut Commands, next: &mut NextState<PipelineState>, error: StageError) {
    commands.insert_resource(PipelineFailure(Some(error)));
    next.set(PipelineState::Failed);
}

fn load(
    mut commands: Commands,
    mut request: ResMut<PipelineRequest>,
    mut times: ResMut<RunTimes>,
    mut next: ResMut<NextState<PipelineState>>,
) {
    let start = Instant::now();
    match input::load(&request.input, input::LoadOptions::of(&request.settings)) {
        Ok(input) => {
            // A voxel model has nothing finer than its voxels: in `Mixed`
            // each of them is three plate layers that stack alike, which
            // is a brick, so it builds in bricks (every later stage reads
            // the request's library).
            let voxels = matches!(input, ModelInput::Voxels(..));
            if voxels && request.settings.config.grid.vertical == Vertical::Mixed {
                let settings = &mut request.settings;
                if let Err(e) = settings.use_vertical(Vertical::Bricks) {
                    fail(&mut commands, &mut next, e.into());
                    return;
                }
            }
            commands.insert_resource(Loaded(input));
            next.set(PipelineState::Voxelize);
        }
        Err(e) => fail(&mut commands, &mut next, e.into()),
    }
    times.0.record("load", start.elapsed());
}

fn voxelize(
    mut commands: Commands,
    request: Res<PipelineRequest>,
    loaded: Option<Res<Loaded>>,
    mut data: ResMut<VoxelData>,
    mut times: ResMut<RunTimes>,
    mut next: ResMut<NextState<PipelineState>>,
) {
    let Some(loaded) = loaded else {
        return;
    };
    let start = Instant::now();
    let up = orient::first_up(&loaded.0, &request.settings);
    match voxelize_input(&request.input, loaded.0.clone(), &request.settings, up) {
        Ok((voxelized, stats, source)) => {
            data.voxelized = Some(voxelized);
            data.stats = stats;
            commands.insert_resource(PaintSource(source));
            next.set(PipelineState::Preprocess);
        }
        Err(e) => fail(&mut commands, &mut next, e.into()),
    }
    times.0.record("voxelize", start.elapsed());
}

fn preprocess(
    mut commands: Commands,
    request: Res<PipelineRequest>,
    loaded: Option<Res<Loaded>>,
    mut data: ResMut<VoxelData>,
    mut times: ResMut<RunTimes>,
    mut next: ResMut<NextState<PipelineState>>,
) {
    let Some(loaded) = loaded else {
        return;
    };
    let start = Instant::now();
    let data = &mut *data;
    let voxelized = data
        .voxelized
        .as_mut()
        .expect("voxelized before preprocessing");
    let mut pre = preprocess_grounded(voxelized, &request.settings);
    times.0.record("preprocess", start.elapsed());
    let start = Instant::now();
    let turned = stand(
        &request.input,
        &loaded.0,
        &request.settings,
        &mut data.stats,
        voxelized,
        &mut pre,
    );
    data.preprocessed = Some(pre);
    if let Some(source) = turned {
        commands.insert_resource(PaintSource(source));
    }
    commands.remove_resource::<Loaded>();
    times.0.record("orient", start.elapsed());
    next.set(PipelineState::Paint);
}
