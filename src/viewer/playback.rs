//! Playback: how far the automaton may run this frame. The decision is a
//! plain function of the controls and the frame time, tested without a
//! window; a system carries it out on the world.

use super::step_back::{StepHistory, restore, snapshot};
use crate::automaton::{CaClock, CaPhase, CaStep, PhaseGate};
use crate::pipeline::{PipelineHold, PipelineState, StepBudget};
use bevy::prelude::*;
use std::time::Duration;

/// A request from a button or a key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlayCommand {
    TogglePlay,
    Step,
    Phase,
    Layer,
    ToEnd,
    Restart,
    /// Take the last step run by hand back.
    Back,
}

/// What to run this frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Advance {
    Nothing,
    /// Whole time steps.
    Steps(u32),
    /// As many whole steps as fit in this much time ("as fast as it goes").
    For(Duration),
    /// One phase of the current step.
    Phase(CaPhase),
    /// The rest of the current step, from this phase on.
    FinishStep(CaPhase),
    /// To the end of the active layer.
    Layer,
    /// Start over.
    Restart,
    /// Put back the automaton as it was before the last step run by hand.
    Back,
}

/// The viewer's playback controls.
#[derive(Resource, Debug, Clone)]
pub struct Playback {
    pub playing: bool,
    /// Time steps per second; `None` runs as fast as the machine goes.
    pub steps_per_second: Option<f32>,
    /// Run every remaining stage without stopping.
    pub to_end: bool,
    /// The phase a phase step runs next.
    pub next_phase: CaPhase,
    accumulator: f32,
    pending: Vec<PlayCommand>,
}

impl Default for Playback {
    fn default() -> Self {
        Self {
            playing: true,
            steps_per_second: Some(30.0),
            to_end: false,
            next_phase: CaPhase::ORDER[0],
            accumulator: 0.0,
            pending: Vec::new(),
        }
    }
}

/// The time a frame may spend on steps when running flat out.
const FLAT_OUT: Duration = Duration::from_millis(12);

impl Playback {
    pub fn command(&mut self, c: PlayCommand) {
        self.pending.push(c);
    }

    /// Whether a phase step is half-way through a time step.
    pub fn mid_step(&self) -> bool {
        self.next_phase != CaPhase::ORDER[0]
    }

    /// Completes a half-done step first, if a phase step left one.
    fn finish_step(&mut self) -> Option<Advance> {
        let from = self.next_phase;
        self.next_phase = CaPhase::ORDER[0];
        (from != CaPhase::ORDER[0]).then_some(Advance::FinishStep(from))
    }

    /// Decides this frame's work from the queued commands and `dt` seconds
    /// of play.
    pub fn plan(&mut self, dt: f32) -> Advance {
        if let Some(c) = (!self.pending.is_empty()).then(|| self.pending.remove(0)) {
            return match c {
                PlayCommand::TogglePlay => {
                    self.playing = !self.playing;
                    self.accumulator = 0.0;
                    if self.playing {
                        self.finish_step().unwrap_or(Advance::Nothing)
                    } else {
                        Advance::Nothing
                    }
                }
                PlayCommand::Step => {
                    self.playing = false;
                    self.finish_step().unwrap_or(Advance::Steps(1))
                }
                PlayCommand::Phase => {
                    self.playing = false;
                    let phase = self.next_phase;
                    self.next_phase = phase.next();
                    Advance::Phase(phase)
                }
                PlayCommand::Layer => {
                    self.playing = false;
                    self.finish_step().unwrap_or(Advance::Layer)
                }
                PlayCommand::ToEnd => {
                    self.to_end = true;
                    self.playing = true;
                    self.finish_step().unwrap_or(Advance::For(FLAT_OUT))
                }
                PlayCommand::Restart => {
                    self.next_phase = CaPhase::ORDER[0];
                    self.to_end = false;
                    self.accumulator = 0.0;
                    Advance::Restart
                }
                PlayCommand::Back => {
                    // A half-run step goes back to its start.
                    self.playing = false;
                    self.next_phase = CaPhase::ORDER[0];
                    Advance::Back
                }
            };
        }
        if !self.playing || self.mid_step() {
            return Advance::Nothing;
        }
        if self.to_end {
            return Advance::For(FLAT_OUT);
        }
        match self.steps_per_second {
            None => Advance::For(FLAT_OUT),
            Some(rate) => {
                self.accumulator += dt * rate;
                let n = self.accumulator.floor();
                self.accumulator -= n;
                if n >= 1.0 {
                    Advance::Steps(n as u32)
                } else {
                    Advance::Nothing
                }
            }
        }
    }
}

/// Keys for every control, as listed in the UI.
pub const SHORTCUTS: [(KeyCode, &str, PlayCommand); 7] = [
    (KeyCode::Space, "Space", PlayCommand::TogglePlay),
    (KeyCode::KeyS, "S", PlayCommand::Step),
    (KeyCode::KeyP, "P", PlayCommand::Phase),
    (KeyCode::KeyL, "L", PlayCommand::Layer),
    (KeyCode::KeyE, "E", PlayCommand::ToEnd),
    (KeyCode::KeyR, "R", PlayCommand::Restart),
    (KeyCode::KeyB, "B", PlayCommand::Back),
];

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<Playback>()
        .init_resource::<StepHistory>()
        .add_systems(PreUpdate, (keyboard, carry_out).chain());
}

fn keyboard(
    keys: Res<ButtonInput<KeyCode>>,
    mut playback: ResMut<Playback>,
    mut egui: bevy_egui::EguiContexts,
) {
    if egui
        .ctx_mut()
        .is_ok_and(|ctx| ctx.egui_wants_keyboard_input())
    {
        return;
    }
    for (key, _, command) in SHORTCUTS {
        if keys.just_pressed(key) {
            playback.command(command);
        }
    }
}

/// Turns the plan into step budgets, phase runs and holds. It runs before
/// `Update`, so the optimize stage's own driver then takes the budget.
fn carry_out(world: &mut World) {
    // Real time, not Bevy's virtual clock: that one advances at most 250 ms
    // a frame, so frames slower than that would run fewer steps than the
    // slider asks. With the real frame time a slow frame runs more steps.
    let dt = world.resource::<Time<Real>>().delta_secs();
    let advance = world.resource_mut::<Playback>().plan(dt);
    let playing = world.resource::<Playback>().playing;
    world.insert_resource(PipelineHold(!playing));
    let optimizing = *world.resource::<State<PipelineState>>().get() == PipelineState::Optimize;
    // Past the automaton, a step (or a phase, or a layer) while paused runs
    // one refinement pass or one connect round.
    if !optimizing
        && matches!(
            advance,
            Advance::Steps(_) | Advance::Phase(_) | Advance::Layer
        )
    {
        world.insert_resource(PipelineHold(false));
    }
    // Steps run by hand can be taken back; any other run forgets them.
    let running = optimizing && !world.resource::<CaClock>().finished;
    match advance {
        Advance::Steps(1) | Advance::Phase(CaPhase::LayerStart) if running && !playing => {
            let kept = snapshot(world);
            world.resource_mut::<StepHistory>().keep(kept);
        }
        // The rest of a step kept at its start, or nothing run.
        Advance::Phase(_) | Advance::FinishStep(_) | Advance::Nothing | Advance::Back
            if optimizing => {}
        _ => world.resource_mut::<StepHistory>().0.clear(),
    }
    carry_out_rest(world, advance, optimizing);
}

/// Runs what `advance` asks for, after the history is kept or cleared.
fn carry_out_rest(world: &mut World, advance: Advance, optimizing: bool) {
    let mut budget = StepBudget::Steps(0);
    match advance {
        Advance::Nothing => {}
        Advance::Steps(n) => budget = StepBudget::Steps(n),
        Advance::Layer => budget = StepBudget::ToLayerEnd,
        Advance::For(limit) => {
            if optimizing {
                run_for(world, limit);
            }
        }
        Advance::Phase(phase) => {
            if optimizing {
                run_phase(world, phase);
            }
        }
        Advance::FinishStep(from) => {
            if optimizing {
                for phase in CaPhase::ORDER.iter().skip_while(|p| **p != from) {
                    run_phase(world, *phase);
                }
            }
        }
        Advance::Restart => {
            let request = world.resource::<crate::pipeline::PipelineRequest>().clone();
            crate::pipeline::restart(world, request);
        }
        Advance::Back => {
            let last = world.resource_mut::<StepHistory>().0.pop();
            if let (true, Some(s)) = (optimizing, last) {
                restore(world, s);
            }
        }
    }
    world.insert_resource(budget);
}

fn run_phase(world: &mut World, phase: CaPhase) {
    if world.resource::<CaClock>().finished {
        return;
    }
    world.insert_resource(PhaseGate(Some(phase)));
    world.run_schedule(CaStep);
    world.insert_resource(PhaseGate(None));
}

fn run_for(world: &mut World, limit: Duration) {
    let start = std::time::Instant::now();
    while start.elapsed() < limit && !world.resource::<CaClock>().finished {
        world.run_schedule(CaStep);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn playing_runs_steps_at_the_chosen_rate() {
        let mut p = Playback {
            steps_per_second: Some(10.0),
            ..Default::default()
        };
        assert_eq!(p.plan(0.05), Advance::Nothing);
        assert_eq!(p.plan(0.05), Advance::Steps(1));
        assert_eq!(p.plan(0.35), Advance::Steps(3));
        // A slow frame (software rendering, 0.75 s) runs the steps its
        // time is worth: 30 steps/s means 22 now and half a step carried.
        p.steps_per_second = Some(30.0);
        p.accumulator = 0.0;
        assert_eq!(p.plan(0.75), Advance::Steps(22));
        assert_eq!(p.plan(0.75), Advance::Steps(23));
        p.steps_per_second = None;
        assert_eq!(p.plan(0.016), Advance::For(FLAT_OUT));
    }

    #[test]
    fn pausing_and_stepping() {
        let mut p = Playback::default();
        p.command(PlayCommand::TogglePlay);
        assert_eq!(p.plan(0.016), Advance::Nothing);
        assert!(!p.playing);
        assert_eq!(
            p.plan(1.0),
            Advance::Nothing,
            "paused: time does not run steps"
        );
        p.command(PlayCommand::Step);
        assert_eq!(p.plan(0.016), Advance::Steps(1));
        p.command(PlayCommand::Layer);
        assert_eq!(p.plan(0.016), Advance::Layer);
    }

    #[test]
    fn phase_steps_walk_the_phases_in_order_and_a_step_finishes_them() {
        let mut p = Playback::default();
        for expected in [CaPhase::LayerStart, CaPhase::Probe, CaPhase::Cluster] {
            p.command(PlayCommand::Phase);
            assert_eq!(p.plan(0.016), Advance::Phase(expected));
        }
        assert!(p.mid_step());
        assert_eq!(p.plan(1.0), Advance::Nothing, "paused mid-step");
        p.command(PlayCommand::Step);
        assert_eq!(p.plan(0.016), Advance::FinishStep(CaPhase::MergeSplit));
        assert!(!p.mid_step());
        p.command(PlayCommand::Step);
        assert_eq!(p.plan(0.016), Advance::Steps(1));
    }

    #[test]
    fn to_end_runs_flat_out_and_restart_resets() {
        let mut p = Playback::default();
        p.command(PlayCommand::Phase);
        assert_eq!(p.plan(0.016), Advance::Phase(CaPhase::LayerStart));
        p.command(PlayCommand::ToEnd);
        assert_eq!(p.plan(0.016), Advance::FinishStep(CaPhase::Probe));
        assert_eq!(p.plan(0.016), Advance::For(FLAT_OUT));
        p.command(PlayCommand::Restart);
        assert_eq!(p.plan(0.016), Advance::Restart);
        assert!(!p.to_end);
    }
}
