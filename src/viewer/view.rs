//! What the user chose to see: colour mode, layer slice, overlays, the
//! selected brick, the build step, a voxel stage instead of bricks.

use super::color_mode::ColorMode;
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
}

/// The brick the user clicked.
#[derive(Resource, Debug, Clone, Copy, Default)]
pub struct Selected(pub Option<Entity>);

pub(super) fn plugin(app: &mut App) {
    app.insert_resource(ViewSettings {
        show_arrows: false,
        show_changes: true,
        ..default()
    })
    .init_resource::<Selected>();
}
