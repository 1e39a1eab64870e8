//! The neighbour calls: registration, `DCF_REG_TABLE`, received phases, the link, telemetry of the table.

use super::*;

/// Initialises `info_out`: its `struct_size`, every value 0.
///
/// # Safety
/// `info_out` is NULL or points to writable memory for a `gvf_dcf_neighbor_info`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_neighbor_info_init(info_out: *mut NeighborInfo) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(info_out) }
}

/// Registers neighbour `neighbor_id` with desired angle `sigma_rad` (wrapped into (-pi, pi]), or updates
/// the angle of one already registered. Refusals: `GVF_DCF_STATUS_INVALID_ID` (0 or the own id),
/// `GVF_DCF_STATUS_NOT_FINITE`, `GVF_DCF_STATUS_TABLE_FULL`, `GVF_DCF_STATUS_CONFINEMENT`.
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_register_neighbor(
    state: *mut State,
    neighbor_id: u8,
    sigma_rad: f32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.register_neighbor(neighbor_id, sigma_rad)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Forgets every neighbour.
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_clear_neighbors(state: *mut State) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.clear_neighbors()?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Handles the fields of a `DCF_REG_TABLE` message: `GVF_DCF_STATUS_NOT_ADDRESSED` (ignored) unless
/// `ac_id` is this aircraft; `nei_id` 0 clears the table; otherwise registers `nei_id` with
/// `desired_sigma_decideg` tenths of a degree (900 = 90 degrees), with the refusals of
/// `gvf_dcf_register_neighbor`.
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_handle_reg_table(
    state: *mut State,
    ac_id: u8,
    nei_id: u8,
    desired_sigma_decideg: i16,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.handle_reg_table(ac_id, nei_id, desired_sigma_decideg)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Stores the phase `theta_rad` (a `DCF_THETA` message) that `sender_id` sent, received at `now_ms`.
/// `GVF_DCF_STATUS_UNKNOWN_NEIGHBOR` if the sender is not registered.
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_receive_phase(
    state: *mut State,
    sender_id: u8,
    theta_rad: f32,
    now_ms: u32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.receive_phase(sender_id, theta_rad, now_ms)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// `gvf_dcf_receive_phase` through the phase gate of `gvf_dcf_set_link`: the neighbour's fresh
/// record is predicted forward at the rate of an aircraft at `speed_mps` (the ground speed) on the
/// nominal circle, or, while a wind is set (`gvf_dcf_get_wind` says active), at the rate the wind
/// tick predicts with; a phase further from the prediction than the gate, such as a late or reordered message, is
/// kept out: `GVF_DCF_STATUS_PHASE_GATED`, the previous record stays (count these for telemetry).
/// After `GVF_DCF_GATE_MAX_REJECTS` in a row the next phase is taken. With the gate off, or
/// `speed_mps` 0, it is `gvf_dcf_receive_phase`.
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_receive_phase_gated(
    state: *mut State,
    sender_id: u8,
    theta_rad: f32,
    now_ms: u32,
    speed_mps: f32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?
            .receive_phase_gated(sender_id, theta_rad, now_ms, speed_mps)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the number of registered neighbours to `count_out`.
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `count_out` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_neighbor_count(
    state: *const State,
    count_out: *mut u8,
) -> gvf_dcf_status {
    run(|| {
        let out = out_ptr(count_out)?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        state.check_initialized()?;
        let count =
            u8::try_from(state.table().len()).map_err(|_| Refused(GVF_DCF_STATUS_OUT_OF_RANGE))?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe { write(out, count) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the neighbour in table slot `index` (0-based, slots fill in registration order) and its age at
/// `now_ms` to `info_out`. `GVF_DCF_STATUS_OUT_OF_RANGE` for `index >= GVF_DCF_MAX_NEIGHBORS`,
/// `GVF_DCF_STATUS_EMPTY_SLOT` for a free slot.
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `info_out` is NULL or points to a
/// readable and writable `gvf_dcf_neighbor_info` whose `struct_size` is set.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_neighbor(
    state: *const State,
    index: u32,
    now_ms: u32,
    info_out: *mut NeighborInfo,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: readable and writable per the contract.
        let out = unsafe { out_versioned(info_out) }?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        let index = usize::try_from(index).map_err(|_| Refused(GVF_DCF_STATUS_OUT_OF_RANGE))?;
        let info = state.neighbor_info(index, now_ms)?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe { out.write(info) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Sets how received phases are aged and checked: `latency_ms`, how long before its arrival a
/// phase was measured (at most `GVF_DCF_MAX_LATENCY_MS` and the configuration's timeout: the age,
/// so the prediction and the freshness, include it), and `phase_gate_rad` in `[0, pi]` (0, the
/// default, is off): how far a phase passed to `gvf_dcf_receive_phase_gated` may be from the
/// prediction of the neighbour's fresh record. Refused, and nothing changed:
/// `GVF_DCF_STATUS_NOT_FINITE`, `GVF_DCF_STATUS_INVALID_CONFIG`.
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_set_link(
    state: *mut State,
    latency_ms: u32,
    phase_gate_rad: f32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.set_link(latency_ms, phase_gate_rad)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the link latency `[ms]` and the phase gate `[rad]` of `gvf_dcf_set_link`
/// (`GVF_DCF_STATUS_OUT_OF_RANGE` for a state overwritten by hand with values outside their ranges).
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `latency_ms_out` and
/// `phase_gate_rad_out` are NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_link(
    state: *const State,
    latency_ms_out: *mut u32,
    phase_gate_rad_out: *mut f32,
) -> gvf_dcf_status {
    run(|| {
        let (latency_out, gate_out) = (out_ptr(latency_ms_out)?, out_ptr(phase_gate_rad_out)?);
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        state.check_initialized()?;
        let (latency_ms, gate_rad) = state.checked_link()?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe {
            write(latency_out, latency_ms);
            write(gate_out, gate_rad);
        }
        Ok(GVF_DCF_STATUS_OK)
    })
}
