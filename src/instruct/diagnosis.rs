//! Whether the sculpture can be built, and if not, exactly why: which brick
//! types are short and by how many, and which parts hang free where.

use crate::brick::{Brick, Layout, Shortfall};
use crate::connect::Obstacle;
use crate::connectivity::BrickComponents;
use crate::stability::StabilityVerdict;
use glam::IVec3;
use serde::Serialize;

/// A component other than the main one: bricks that are not attached.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoosePart {
    /// Bricks in it.
    pub bricks: usize,
    /// Its lowest layer.
    pub lowest_layer: i32,
    /// Centre of its bricks' pivots in the layer plane.
    pub around: [i32; 2],
    /// Proven stuck: no layout of the voxels joins it (an obstacle lies in
    /// it); otherwise the connect stage neither joined it nor proved it.
    pub proven: bool,
}

/// Whether the sculpture can be built, and if not, why.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Diagnosis {
    /// One piece, no type short, and (where analysed) it stands.
    pub buildable: bool,
    /// Pieces of the layout.
    pub components: usize,
    /// Brick types and colours the inventory lacks.
    pub shortfalls: Vec<Shortfall>,
    /// The pieces other than the largest.
    pub loose_parts: Vec<LoosePart>,
    /// Proof that no layout can be one piece, with the places.
    pub obstacles: Vec<Obstacle>,
    /// Pivots of the bricks whose loss would split the sculpture.
    pub weak_points: Vec<[i32; 3]>,
    /// Whether the bricks were limited to an inventory.
    pub within_inventory: bool,
    /// Whether it stands and holds by the force model; `None` when the
    /// stability stage is off.
    pub stability: Option<StabilityVerdict>,
}

/// Judges `layout`: its pieces, what the inventory lacks, the proofs and
/// the stability verdict, as one diagnosis.
pub fn diagnose(
    layout: &Layout,
    components: &BrickComponents,
    shortfalls: Vec<Shortfall>,
    obstacles: Vec<Obstacle>,
    weak_points: &[Brick],
    stability: Option<StabilityVerdict>,
) -> Diagnosis {
    let loose_parts = (1..components.count() as u32)
        .map(|c| {
            let bricks: Vec<_> = components.bricks_of(c).map(|i| layout.bricks[i]).collect();
            let proven = obstacles.iter().any(|o| {
                let at = IVec3::from_array(o.at);
                bricks.iter().any(|b| b.cells().any(|c| c == at))
            });
            let n = bricks.len() as i32;
            let sx: i32 = bricks.iter().map(|b| b.pos.x).sum();
            let sz: i32 = bricks.iter().map(|b| b.pos.z).sum();
            LoosePart {
                bricks: bricks.len(),
                lowest_layer: bricks.iter().map(|b| b.pos.y).min().unwrap_or(0),
                around: [sx / n, sz / n],
                proven,
            }
        })
        .collect();
    Diagnosis {
        // A sculpture of no bricks is never buildable.
        buildable: components.count() == 1
            && shortfalls.is_empty()
            && stability.as_ref().is_none_or(|s| s.stands),
        components: components.count(),
        shortfalls,
        loose_parts,
        obstacles,
        weak_points: weak_points.iter().map(|b| b.pos.to_array()).collect(),
        within_inventory: false,
        stability,
    }
}

impl Diagnosis {
    /// One sentence per problem, as the CLI prints and the LDraw header keeps.
    pub fn reasons(&self) -> Vec<String> {
        let mut out = Vec::new();
        if !self.shortfalls.is_empty() {
            let parts: Vec<String> = self.shortfalls.iter().map(Shortfall::describe).collect();
            out.push(format!("short of {}", join_and(&parts)));
        }
        if self.components == 0 {
            out.push("the sculpture has no bricks".to_string());
        }
        for o in self.obstacles.iter().take(5) {
            out.push(format!(
                "no layout can connect it: the part of {} voxel{} at (x {}, y {}, z {}) {}",
                o.voxels,
                if o.voxels == 1 { "" } else { "s" },
                o.at[0],
                o.at[1],
                o.at[2],
                o.kind.describe()
            ));
        }
        if self.components > 1 {
            let shown: Vec<String> = self
                .loose_parts
                .iter()
                .take(5)
                .map(|p| {
                    format!(
                        "{} brick{} at layer {} around (x {}, z {}){}",
                        p.bricks,
                        if p.bricks == 1 { "" } else { "s" },
                        p.lowest_layer,
                        p.around[0],
                        p.around[1],
                        if p.proven {
                            " (proven: no layout joins it)"
                        } else {
                            " (not joined, not proven)"
                        }
                    )
                })
                .collect();
            let more = self.loose_parts.len().saturating_sub(5);
            let tail = if more > 0 {
                format!(" and {more} more parts")
            } else {
                String::new()
            };
            out.push(format!(
                "{} components: {}{tail} hang free",
                self.components,
                shown.join("; ")
            ));
        }
        if let Some(s) = &self.stability {
            out.extend(s.reasons());
        }
        out
    }

    /// The lines the LDraw header carries: buildable or not, and why.
    pub fn header_notes(&self) -> Vec<String> {
        let mut notes = vec![if self.buildable {
            format!(
                "BUILDABLE: one connected piece{}{}",
                self.stands_note(),
                self.owned_note()
            )
        } else {
            "NOT BUILDABLE".to_string()
        }];
        notes.extend(self.reasons());
        notes
    }

    /// The verdict in one line, as `build` prints it.
    pub fn summary(&self) -> String {
        if self.buildable {
            format!(
                "this builds: one connected piece{}{}",
                self.stands_note(),
                self.owned_note()
            )
        } else {
            format!("not buildable: {}", self.reasons().join("; "))
        }
    }
}

impl Diagnosis {
    fn stands_note(&self) -> String {
        match &self.stability {
            Some(s) => format!(
                " that stands on {} (its most loaded knob uses {} of its clutch)",
                match s.support {
                    crate::config::Support::Table => "a table",
                    crate::config::Support::Baseplate => "a baseplate",
                },
                s.exactness.percent(s.max_utilisation.unwrap_or(0.0))
            ),
            None => String::new(),
        }
    }

    fn owned_note(&self) -> &'static str {
        if self.within_inventory {
            ", within the bricks you own"
        } else {
            " (the parts list says what to buy)"
        }
    }
}

fn join_and(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
    }
}
