use super::BrickColor;
use bevy::platform::collections::HashMap;
use bevy::prelude::Resource;
use glam::IVec3;

/// The colour each voxel of the model must keep, whatever brick covers
/// it: a visible voxel's matched LEGO colour, and for every other voxel
/// (hidden inside, or the whole model when it has no colour) the wildcard,
/// which merges with anything. Every stage after painting reads it when it
/// re-tiles or splits bricks, so none changes a visible voxel's colour,
/// except where the connect stage lets a loose part's colour yield so a
/// brick can join it (`recolor`).
#[derive(Resource, Debug, Clone, Default, PartialEq)]
pub struct VoxelColors {
    codes: HashMap<IVec3, u16>,
    /// The model's own colour at each painted voxel, before matching.
    source: HashMap<IVec3, [u8; 3]>,
}

impl VoxelColors {
    /// Paints `cell` with LDraw colour `code`, matched from `source`.
    pub fn paint(&mut self, cell: IVec3, code: u16, source: [u8; 3]) {
        self.codes.insert(cell, code);
        self.source.insert(cell, source);
    }

    /// Gives the painted `cell` colour `code` instead, keeping the model's
    /// own colour there: where a loose part can join the rest only
    /// through a brick across a colour boundary, the connect stage lets
    /// the part's side yield.
    pub(crate) fn recolor(&mut self, cell: IVec3, code: u16) {
        if let Some(c) = self.codes.get_mut(&cell) {
            *c = code;
        }
    }

    /// The colour a brick covering `cell` must have.
    #[inline]
    pub fn color_at(&self, cell: IVec3) -> BrickColor {
        self.codes
            .get(&cell)
            .map_or(BrickColor::Wildcard, |&c| BrickColor::Ldraw(c))
    }

    /// The model's colour at `cell` before matching, where it was painted.
    pub fn source_at(&self, cell: IVec3) -> Option<[u8; 3]> {
        self.source.get(&cell).copied()
    }

    /// The merged colour of `cells`: what a brick covering them all must
    /// be, or `None` when two of them have different colours.
    pub fn merged(&self, cells: impl IntoIterator<Item = IVec3>) -> Option<BrickColor> {
        cells
            .into_iter()
            .try_fold(BrickColor::Wildcard, |acc, c| acc.merged(self.color_at(c)))
    }

    /// Painted voxels with their colour, in no particular order.
    pub fn iter(&self) -> impl Iterator<Item = (IVec3, u16)> + '_ {
        self.codes.iter().map(|(&c, &code)| (c, code))
    }

    /// Painted voxels.
    pub fn len(&self) -> usize {
        self.codes.len()
    }

    /// Whether no voxel is painted.
    pub fn is_empty(&self) -> bool {
        self.codes.is_empty()
    }
}
