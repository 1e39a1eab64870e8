//! The wind: the wind the wind tick accounts for, its bound, and the on-board wind estimate.

use super::*;

/// Sets the wind `gvf_dcf_step_wind` accounts for, until the next call: its phase is computed
/// here, once (call it when the wind estimate changes, not every tick). A wind above the bound of
/// `gvf_dcf_set_wind_bound` times the airspeed is scaled down to it; no wind, a bound of 0 or an
/// airspeed below 1 m/s turn the wind off. Refused, and nothing changed:
/// `GVF_DCF_STATUS_STRUCT_SIZE`, `GVF_DCF_STATUS_NOT_FINITE`, `GVF_DCF_STATUS_OUT_OF_RANGE` (a
/// component above 1000 m/s in magnitude, an airspeed outside `[0, 1000]`).
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call; `wind`
/// is NULL or points to a readable `gvf_dcf_wind`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_set_wind(state: *mut State, wind: *const Wind) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        let state = unsafe { borrow_mut(state) }?;
        // Both pointers, then the state, then the wind's size.
        let wind = checked(wind)?;
        state.check_initialized()?;
        // SAFETY: readable per the contract, by its size.
        unsafe { with_versioned(wind, |wind| Ok(state.set_wind(wind)?)) }?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Copies the wind last set (`gvf_dcf_set_wind`, as given) to `wind_out`, and writes 1 to
/// `active_out` when the wind tick accounts for it (a bound above 0, an airspeed of at least
/// 1 m/s), else 0. `GVF_DCF_STATUS_OUT_OF_RANGE` (nothing written) for a state overwritten by
/// hand with a wind `gvf_dcf_set_wind` would refuse.
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `wind_out` is NULL or points to a
/// readable and writable `gvf_dcf_wind` whose `struct_size` is set; `active_out` is NULL or
/// writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_wind(
    state: *const State,
    wind_out: *mut Wind,
    active_out: *mut u32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: readable and writable per the contract.
        let out = unsafe { out_versioned(wind_out) }?;
        let active = out_ptr(active_out)?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        state.check_initialized()?;
        // Both refusals are OUT_OF_RANGE: the tag first, then the wind (fewer values held
        // across the wind's check).
        let active_now = state.track_store().wind_of()?.is_some();
        let wind = state.checked_wind()?;
        // SAFETY: checked by out_versioned and out_ptr; writable per the contract.
        unsafe {
            out.write(wind);
            write(active, u32::from(active_now));
        }
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Initialises `wind_out`: its `struct_size`, no wind, the airspeed unknown (0).
///
/// # Safety
/// `wind_out` is NULL or points to writable memory for a `gvf_dcf_wind`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_wind_init(wind_out: *mut Wind) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(wind_out) }
}

/// Sets the strongest wind `gvf_dcf_step_wind` accounts for, as a share of the airspeed
/// (`|w| / v`, in `[0, GVF_DCF_MAX_WIND_RATIO]`; 0, the default, turns the wind off): a stronger
/// wind, such as an estimate gone wrong, is scaled down to it. The circles are moved by up to
/// `bound S` across the wind, so the confinement disc (`gvf_dcf_get_confinement_radius`) grows to
/// `(r + pi k N)(1 + bound)`; the circles' radii, and so the bound `r - pi k N >= 1 m`, do not
/// change. Refused, and nothing changed: `GVF_DCF_STATUS_NOT_FINITE`,
/// `GVF_DCF_STATUS_INVALID_CONFIG`.
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_set_wind_bound(
    state: *mut State,
    ratio_max: f32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.set_wind_bound(ratio_max)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the wind bound of `gvf_dcf_set_wind_bound` to `ratio_out` (`GVF_DCF_STATUS_OUT_OF_RANGE`
/// for a state overwritten by hand with a bound outside its range).
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `ratio_out` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_wind_bound(
    state: *const State,
    ratio_out: *mut f32,
) -> gvf_dcf_status {
    run(|| {
        let out = out_ptr(ratio_out)?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        state.check_initialized()?;
        let ratio = state.checked_wind_ratio_max()?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe { write(out, ratio) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Initialises `estimator_out`, an on-board wind estimate from the ground velocity alone (at
/// constant airspeed the ground velocities lie on a circle of radius the airspeed about the wind),
/// forgetting old samples with the time constant `tau_s` in `[GVF_DCF_WIND_MIN_TAU_S,
/// GVF_DCF_WIND_MAX_TAU_S]` (`GVF_DCF_WIND_DEFAULT_TAU_S`: 60 s, a lap and a half of the paper's
/// circle). Refused, and nothing written: `GVF_DCF_STATUS_NOT_FINITE`,
/// `GVF_DCF_STATUS_INVALID_CONFIG`.
///
/// # Safety
/// `estimator_out` is NULL or points to writable memory for a `gvf_dcf_wind_estimator`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_wind_estimator_init(
    estimator_out: *mut WindEstimator,
    tau_s: f32,
) -> gvf_dcf_status {
    run(|| {
        let out = out_ptr(estimator_out)?;
        let estimator = WindEstimator::new(tau_s)?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe { write(out, estimator) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Adds one ground-velocity sample (east, north) `[m/s]` taken `dt_s` after the previous one, in
/// `(0, GVF_DCF_WIND_MAX_DT_S]` `[s]` (the navigation period). Refused, and nothing changed:
/// `GVF_DCF_STATUS_NOT_FINITE`, `GVF_DCF_STATUS_OUT_OF_RANGE` (a component above 1000 m/s in
/// magnitude, `dt_s` outside its range).
///
/// # Safety
/// `estimator` is NULL or points to a `gvf_dcf_wind_estimator` not accessed elsewhere during the
/// call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_wind_estimator_update(
    estimator: *mut WindEstimator,
    velocity_east_mps: f32,
    velocity_north_mps: f32,
    dt_s: f32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract; every bit pattern is a valid estimator (plain data).
        unsafe { borrow_mut(estimator) }?.update(velocity_east_mps, velocity_north_mps, dt_s)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the estimated wind and airspeed to `wind_out` (its `struct_size` set: ready for
/// `gvf_dcf_set_wind`). `GVF_DCF_STATUS_NOT_READY` until the samples span enough headings (about
/// 230 degrees of a lap), `GVF_DCF_STATUS_OUT_OF_RANGE` for an estimator overwritten by hand or a
/// fit with no valid circle; nothing is written then.
///
/// # Safety
/// `estimator` is NULL or points to a readable `gvf_dcf_wind_estimator`; `wind_out` is NULL or
/// points to a readable and writable `gvf_dcf_wind` whose `struct_size` is set.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_wind_estimator_get(
    estimator: *const WindEstimator,
    wind_out: *mut Wind,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: readable and writable per the contract.
        let out = unsafe { out_versioned(wind_out) }?;
        // SAFETY: readable per the contract.
        let estimate = unsafe { borrow(estimator) }?.estimate()?;
        let wind = Wind {
            struct_size: Wind::STRUCT_SIZE,
            east_mps: estimate.east_mps,
            north_mps: estimate.north_mps,
            airspeed_mps: estimate.airspeed_mps,
        };
        // SAFETY: checked by out_versioned; writable per the contract.
        unsafe { out.write(wind) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the centre of the circle of radius `radius_m` that `gvf_dcf_step_wind` flies, as an
/// offset from the formation's centre (east, north) `[m]`: `(|w| / v) radius_m` across the wind,
/// towards the side the aircraft flies downwind, `(0, 0)` without a wind. For telemetry (where the GCS draws the circle). Refused:
/// `GVF_DCF_STATUS_NOT_FINITE`, `GVF_DCF_STATUS_OUT_OF_RANGE` (a state overwritten by hand).
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `east_m_out` and `north_m_out` are NULL
/// or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_wind_center(
    state: *const State,
    radius_m: f32,
    east_m_out: *mut f32,
    north_m_out: *mut f32,
) -> gvf_dcf_status {
    run(|| {
        let (east_out, north_out) = (out_ptr(east_m_out)?, out_ptr(north_m_out)?);
        // SAFETY: readable per the contract.
        let offset = unsafe { borrow(state) }?.wind_center_offset_m(radius_m)?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe {
            write(east_out, offset.x);
            write(north_out, offset.y);
        }
        Ok(GVF_DCF_STATUS_OK)
    })
}
