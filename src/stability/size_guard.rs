//! Whether a sculpture is analysed at all: at most `stability.max_bricks`
//! bricks, and no more than the memory free for the force program, so a
//! run never starts an analysis it cannot finish.

use crate::voxel::budget::available_bytes;

/// What the force program allocates per brick at its peak, measured:
/// `analyze` of the corpus's dragon (15,554 bricks) peaks at 344 MB,
/// the bunny at 64 (4,360) at 120 MB; about 20 KB a brick, rounded up.
const BYTES_PER_BRICK: u64 = 24 << 10;

/// Why a sculpture was not analysed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, thiserror::Error)]
#[serde(rename_all = "snake_case")]
pub enum NotAnalysed {
    /// More bricks than `stability.max_bricks`.
    #[error(
        "{bricks} bricks are more than stability.max_bricks ({max}); raise it in a config to analyse"
    )]
    TooMany {
        /// The sculpture's bricks.
        bricks: usize,
        /// The limit.
        max: u32,
    },
    /// The program would need more memory than is free.
    #[error(
        "{bricks} bricks need about {mib} MiB for the force program and {free_mib} MiB are free; close other programs or build at a lower --resolution"
    )]
    OutOfMemory {
        /// The sculpture's bricks.
        bricks: usize,
        /// What the program would take.
        mib: u64,
        /// What is free.
        free_mib: u64,
    },
}

/// `None` where `bricks` bricks may be analysed.
pub fn not_analysed(bricks: usize, max_bricks: u32) -> Option<NotAnalysed> {
    if bricks > max_bricks as usize {
        return Some(NotAnalysed::TooMany {
            bricks,
            max: max_bricks,
        });
    }
    let need = (bricks as u64).saturating_mul(BYTES_PER_BRICK);
    match available_bytes() {
        Some(free) if need > free => Some(NotAnalysed::OutOfMemory {
            bricks,
            mib: need >> 20,
            free_mib: free >> 20,
        }),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn more_bricks_than_the_limit_are_not_analysed() {
        assert_eq!(
            not_analysed(11, 10),
            Some(NotAnalysed::TooMany {
                bricks: 11,
                max: 10
            })
        );
        assert_eq!(not_analysed(10, 10), None);
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn a_program_larger_than_the_free_memory_is_not_started() {
        let free = available_bytes().expect("Linux says what memory is free");
        // Twice what is free, whatever else frees memory meanwhile.
        let bricks = (free / BYTES_PER_BRICK * 2 + 1) as usize;
        match not_analysed(bricks, u32::MAX) {
            Some(NotAnalysed::OutOfMemory { mib, free_mib, .. }) => assert!(mib > free_mib),
            other => panic!("{other:?}"),
        }
    }
}
