//! Stepping back in time. Before each time step run by hand (step, or the
//! first phase of a step), the active layer's window is kept; "back" puts
//! the last one back exactly: the bricks with their failure counts and
//! picks, the clock, the best layer, the step's counts and the cost trace.
//! Steps run while playing are not kept, and forget what was.

use crate::automaton::ecs_grid::brick_of;
use crate::automaton::{CaClock, CaConfig, LayerBest, LayerTrace, StepStats, bricks_in_window};
use crate::brick::{
    ActiveLayer, BestMerge, Brick, BrickBundle, BrickColor, BrickDims, GridPos, MergeFails,
    Occupancy,
};
use bevy::prelude::*;

/// The most steps kept.
const KEPT: usize = 100;

/// One brick as a step may change it.
#[derive(Debug, Clone, PartialEq)]
struct KeptBrick {
    brick: Brick,
    fails: u32,
    best: Option<IVec3>,
    active: bool,
}

/// The automaton just before a step.
#[derive(Debug, Clone)]
pub struct Snapshot {
    window: (i32, i32),
    bricks: Vec<KeptBrick>,
    clock: CaClock,
    best: LayerBest,
    stats: StepStats,
    trace: LayerTrace,
}

/// The steps that can be taken back, oldest first.
#[derive(Resource, Debug, Default)]
pub struct StepHistory(pub Vec<Snapshot>);

/// The brick an entity is, if it is one.
fn brick(world: &World, e: Entity) -> Option<Brick> {
    let entity = world.entity(e);
    Some(brick_of(
        entity.get::<GridPos>()?,
        entity.get::<BrickDims>()?,
        entity.get::<BrickColor>()?,
    ))
}

/// The automaton as it is, before a step.
pub fn snapshot(world: &World) -> Snapshot {
    let occupancy = world.resource::<Occupancy>();
    let max_height = world
        .get_resource::<CaConfig>()
        .map_or(1, |c| c.library.max_height());
    let window = LayerBest::window_of(
        world.resource::<CaClock>().layer,
        max_height,
        occupancy.dims().y,
    );
    let bricks = bricks_in_window(window, occupancy)
        .into_iter()
        .filter_map(|e| {
            let entity = world.entity(e);
            Some(KeptBrick {
                brick: brick(world, e)?,
                fails: entity.get::<MergeFails>().map_or(0, |f| f.0),
                best: entity.get::<BestMerge>().and_then(|b| b.0),
                active: entity.contains::<ActiveLayer>(),
            })
        })
        .collect();
    Snapshot {
        window,
        bricks,
        clock: world.resource::<CaClock>().clone(),
        best: world.resource::<LayerBest>().clone(),
        stats: world.resource::<StepStats>().clone(),
        trace: world.resource::<LayerTrace>().clone(),
    }
}

/// Puts the automaton back as `s` was.
pub fn restore(world: &mut World, s: Snapshot) {
    // What the steps since made of the window goes; the kept bricks cover
    // the same voxels.
    for e in bricks_in_window(s.window, world.resource::<Occupancy>()) {
        if let Some(b) = brick(world, e) {
            world.resource_mut::<Occupancy>().remove(&b);
        }
        world.despawn(e);
    }
    for k in s.bricks {
        let mut bundle = BrickBundle::new(k.brick);
        bundle.fails = MergeFails(k.fails);
        bundle.best = BestMerge(k.best);
        let mut entity = world.spawn(bundle);
        if k.active {
            entity.insert(ActiveLayer);
        }
        let id = entity.id();
        world.resource_mut::<Occupancy>().place(&k.brick, id);
    }
    world.insert_resource(s.clock);
    world.insert_resource(s.best);
    world.insert_resource(s.stats);
    world.insert_resource(s.trace);
}

impl StepHistory {
    /// Keeps `s`, dropping the oldest past `KEPT`.
    pub fn keep(&mut self, s: Snapshot) {
        if self.0.len() == KEPT {
            self.0.remove(0);
        }
        self.0.push(s);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Settings;
    use crate::pipeline::{PipelineRequest, PipelineState, StepBudget, headless_app, layout_of};

    #[test]
    fn a_step_taken_back_leaves_the_world_as_it_was_and_runs_again_the_same() {
        let mut settings = Settings::embedded_default();
        settings.config.optimizer.seed = 1;
        let mut app = headless_app(PipelineRequest {
            input: super::super::samples_dir().join("block-6x2x6.vox"),
            settings,
        });
        app.insert_resource(StepBudget::Steps(0));
        while *app.world().resource::<State<PipelineState>>().get() != PipelineState::Optimize {
            app.update();
        }
        let step = |app: &mut App| {
            app.insert_resource(StepBudget::Steps(1));
            app.update();
            app.insert_resource(StepBudget::Steps(0));
        };
        // Two steps, keeping the world before the second.
        step(&mut app);
        let kept = snapshot(app.world());
        let before = layout_of(app.world_mut());
        step(&mut app);
        let after = layout_of(app.world_mut());
        assert_ne!(after, before, "the second step changes the layer");
        restore(app.world_mut(), kept);
        assert_eq!(layout_of(app.world_mut()), before);
        assert_eq!(app.world().resource::<CaClock>().step, 1);
        // Failure counts and picks came back too: the step runs again the same.
        step(&mut app);
        assert_eq!(layout_of(app.world_mut()), after);
    }
}
