//! The memory guard: a grid is refused before anything is allocated when
//! its cell count passes `grid.max_cells` or what the whole run would
//! allocate for it passes the memory the machine (and the process's
//! address-space limit) has free.

use super::grid::GridError;

/// What a run allocates per grid cell at its peak, measured: the heart at
/// resolution 256 (8.2 million cells, 215,000 bricks) peaks at 477 MB, 53
/// bytes a cell over the process's own 40 MB — the voxel stages' grids,
/// the pointer matrix and its brick table, the automaton's per-brick
/// caches, the layout indices of refinement and connect. Rounded up.
pub const BYTES_PER_CELL: u64 = 56;
/// The process itself before any grid.
const BASE_BYTES: u64 = 64 << 20;

/// Checks a grid of `dims` (counted in 64 bits, so no count can wrap)
/// against the cell budget and the free memory.
pub fn check_cells(dims: [u64; 3], max_cells: u64) -> Result<(), GridError> {
    let [nx, ny, nz] = dims;
    let cells = nx
        .checked_mul(ny)
        .and_then(|c| c.checked_mul(nz))
        .unwrap_or(u64::MAX);
    let estimate = cells
        .saturating_mul(BYTES_PER_CELL)
        .saturating_add(BASE_BYTES);
    if cells > max_cells {
        return Err(GridError::TooLarge {
            nx,
            ny,
            nz,
            cells,
            budget: max_cells,
            mib: estimate >> 20,
        });
    }
    if let Some(free) = available_bytes()
        && estimate > free
    {
        return Err(GridError::OutOfMemory {
            nx,
            ny,
            nz,
            mib: estimate >> 20,
            free_mib: free >> 20,
        });
    }
    Ok(())
}

/// Memory this process may still take: the machine's available memory,
/// or less when an address-space limit (`ulimit -v`) leaves less room.
/// `None` where the system does not say (not Linux).
pub fn available_bytes() -> Option<u64> {
    let field = |text: &str, key: &str| -> Option<u64> {
        let line = text.lines().find(|l| l.starts_with(key))?;
        line.split_whitespace().nth(1)?.parse().ok()
    };
    let meminfo = std::fs::read_to_string("/proc/meminfo").ok()?;
    let mut free = field(&meminfo, "MemAvailable:")?.saturating_mul(1024);
    if let Ok(limits) = std::fs::read_to_string("/proc/self/limits")
        && let Some(line) = limits.lines().find(|l| l.starts_with("Max address space"))
        && let Some(limit) = line
            .split_whitespace()
            .nth(3)
            .and_then(|w| w.parse::<u64>().ok())
    {
        let used = std::fs::read_to_string("/proc/self/status")
            .ok()
            .and_then(|s| field(&s, "VmSize:"))
            .unwrap_or(0)
            .saturating_mul(1024);
        free = free.min(limit.saturating_sub(used));
    }
    Some(free)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_that_would_wrap_are_refused_not_wrapped() {
        let e = check_cells([1 << 32, 1 << 32, 1 << 32], u64::MAX).unwrap_err();
        assert!(matches!(e, GridError::OutOfMemory { .. }), "{e}");
        let e = check_cells([65536, 65536, 65536], 1 << 27).unwrap_err();
        assert!(
            e.to_string().contains("over the budget of 134217728"),
            "{e}"
        );
        assert!(check_cells([8, 8, 8], 1 << 27).is_ok());
    }
}
