//! The load, voxelize and preprocess stages: each runs its plain function
//! once and moves the state on.

use super::{PipelineFailure, PipelineRequest, PipelineState, RunTimes, VoxelData};
use crate::input::{self, ModelInput};
use crate::paint::PaintSource;
use crate::prepare::voxelize_input;
use crate::run_state::StageError;
use crate::voxel;
use bevy::prelude::*;
use std::time::Instant;

/// The loaded input, between the load and voxelize stages.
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
    request: Res<PipelineRequest>,
    mut times: ResMut<RunTimes>,
    mut next: ResMut<NextState<PipelineState>>,
) {
    let start = Instant::now();
    match input::load(&request.input, input::LoadOptions::of(&request.settings)) {
        Ok(input) => {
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
    let input = loaded.0.clone();
    commands.remove_resource::<Loaded>();
    match voxelize_input(&request.input, input, &request.settings) {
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
    request: Res<PipelineRequest>,
    mut data: ResMut<VoxelData>,
    mut times: ResMut<RunTimes>,
    mut next: ResMut<NextState<PipelineState>>,
) {
    let start = Instant::now();
    let data = &mut *data;
    let voxelized = data
        .voxelized
        .as_mut()
        .expect("voxelized before preprocessing");
    let mut pre = voxel::preprocess(&voxelized.solid, &request.settings.config.preprocess);
    voxel::ground(voxelized, &mut pre);
    data.preprocessed = Some(pre);
    times.0.record("preprocess", start.elapsed());
    next.set(PipelineState::Paint);
}
