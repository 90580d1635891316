//! What the user chose to see: colour mode, layer slice, overlays, the
//! selected brick, the build step, a voxel stage instead of bricks.

use super::color_mode::ColorMode;
use crate::automaton::CaClock;
use crate::pipeline::PipelineState;
use bevy::prelude::*;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Slice {
    #[default]
    All,
    /// Layers 0..=k.
    UpTo(i32),
    /// Layer k alone.
    Only(i32),
}

impl Slice {
    /// Whether a brick from layer `bottom` to layer `top` is shown.
    pub fn shows(self, bottom: i32, top: i32) -> bool {
        match self {
            Slice::All => true,
            Slice::UpTo(k) => bottom <= k,
            Slice::Only(k) => bottom <= k && top >= k,
        }
    }
}

/// The slice in force this frame: the user's, or while the automaton runs
/// with `follow_layer` on and no slice chosen, the layers up to the active
/// one, so the layer being optimized is never hidden under the next.
/// Drawing, outlines and picking all go by it; the camera rises to the
/// followed layer and the renderer tints it, so hiding, framing and tinting
/// go together by this one decision.
#[derive(Resource, Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ShownSlice {
    pub slice: Slice,
    /// The active layer, while it is followed.
    pub followed: Option<i32>,
}

impl ViewSettings {
    /// What to show while layer `active` is optimized (`None`: the
    /// automaton is not running).
    pub fn shown_slice(&self, active: Option<i32>) -> ShownSlice {
        match (self.slice, active) {
            (Slice::All, Some(layer)) if self.follow_layer => ShownSlice {
                slice: Slice::UpTo(layer),
                followed: Some(layer),
            },
            (slice, _) => ShownSlice {
                slice,
                followed: None,
            },
        }
    }
}

fn update_shown_slice(
    view: Res<ViewSettings>,
    state: Res<State<PipelineState>>,
    clock: Option<Res<CaClock>>,
    mut shown: ResMut<ShownSlice>,
) {
    let active = clock
        .filter(|c| *state.get() == PipelineState::Optimize && !c.finished && c.layer >= 0)
        .map(|c| c.layer);
    let now = view.shown_slice(active);
    if *shown != now {
        *shown = now;
    }
}

/// The voxel grids of the voxelization stage (the seed's Figures 3.7,
/// 3.12, 3.13).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VoxelStageView {
    Ray,
    BoxShell,
    SolidBox,
    Hybrid,
    Hollow,
}

impl VoxelStageView {
    pub const ALL: [VoxelStageView; 5] = [
        VoxelStageView::Ray,
        VoxelStageView::BoxShell,
        VoxelStageView::SolidBox,
        VoxelStageView::Hybrid,
        VoxelStageView::Hollow,
    ];

    pub fn label(self) -> &'static str {
        match self {
            Self::Ray => "ray parity",
            Self::BoxShell => "box shell",
            Self::SolidBox => "solid box",
            Self::Hybrid => "hybrid",
            Self::Hollow => "hollow",
        }
    }
}

#[derive(Resource, Debug, Clone, Default)]
pub struct ViewSettings {
    pub color_mode: ColorMode,
    pub slice: Slice,
    /// Phase 1's best-merge direction of every active cell.
    pub show_arrows: bool,
    /// Outline the bricks the last step made.
    pub show_changes: bool,
    /// Weak points (articulation bricks) outlined.
    pub show_weak_points: bool,
    /// The bricks above the joints that use most of their clutch outlined.
    pub show_weak_joints: bool,
    /// Build-order scrubber: show steps up to this one.
    pub build_step: Option<usize>,
    pub voxel_stage: Option<VoxelStageView>,
    /// The source mesh as a translucent overlay.
    pub show_source: bool,
    /// While the automaton runs, hide the layers above the active one.
    pub follow_layer: bool,
}

/// The brick the user clicked.
#[derive(Resource, Debug, Clone, Copy, Default)]
pub struct Selected(pub Option<Entity>);

pub(super) fn plugin(app: &mut App) {
    app.insert_resource(ViewSettings {
        show_arrows: false,
        show_changes: true,
        follow_layer: true,
        ..default()
    })
    .init_resource::<Selected>()
    .init_resource::<ShownSlice>()
    .add_systems(PreUpdate, update_shown_slice);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_active_layer_is_never_hidden_under_the_next() {
        let mut view = ViewSettings {
            follow_layer: true,
            ..default()
        };
        assert_eq!(
            view.shown_slice(Some(3)),
            ShownSlice {
                slice: Slice::UpTo(3),
                followed: Some(3)
            }
        );
        assert_eq!(view.shown_slice(None).slice, Slice::All, "not optimizing");
        assert_eq!(view.shown_slice(None).followed, None);
        view.slice = Slice::Only(5);
        assert_eq!(
            view.shown_slice(Some(3)),
            ShownSlice {
                slice: Slice::Only(5),
                followed: None
            },
            "the user's"
        );
        view.slice = Slice::All;
        view.follow_layer = false;
        assert_eq!(view.shown_slice(Some(3)).slice, Slice::All);
        assert_eq!(view.shown_slice(Some(3)).followed, None);
        // A brick from layer 1 to 3 is in "only 2", one from 3 to 4 is not;
        // "up to 2" shows what starts at 2 or below.
        assert!(Slice::Only(2).shows(1, 3) && !Slice::Only(2).shows(3, 4));
        assert!(Slice::UpTo(2).shows(2, 5) && !Slice::UpTo(2).shows(3, 3));
    }
}
