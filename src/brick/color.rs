use bevy::prelude::Component;
use serde::Serialize;

/// A brick's colour: an LDraw colour code, or the wildcard that merges with
/// anything (interior voxels), as in the seed's Figure 3.18.
#[derive(Component, Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub enum BrickColor {
    /// A hidden brick: it may be any colour.
    Wildcard,
    /// A visible brick of this LDraw colour code.
    Ldraw(u16),
}

impl BrickColor {
    /// The colour of a merge of `self` and `other`, if they may merge: equal
    /// colours, or either is the wildcard (the other one wins).
    pub fn merged(self, other: BrickColor) -> Option<BrickColor> {
        match (self, other) {
            (a, b) if a == b => Some(a),
            (BrickColor::Wildcard, b) => Some(b),
            (a, BrickColor::Wildcard) => Some(a),
            _ => None,
        }
    }
}
