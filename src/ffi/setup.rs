//! The state's life: the configuration's defaults, `gvf_dcf_init`, the configuration, the shape and the confinement disc.

use super::*;

/// Writes the default configuration (the paper's flight: r = 80 m, k = 10, ke = kn = 1, s = +1,
/// roll limit 0.7 rad, timeout 1500 ms, 4 neighbours, phase prediction on) and its `struct_size` to
/// `config_out`: the way to initialise a `gvf_dcf_config`.
///
/// # Safety
/// `config_out` is NULL or points to writable memory for a `gvf_dcf_config`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_config_default(config_out: *mut Config) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(config_out) }
}

/// Initialises `state` for aircraft `own_id` (1..255) with `config` and an empty neighbour table.
///
/// # Safety
/// `state` is NULL or points to writable memory for a `gvf_dcf_state` (holding anything: it is only
/// written), not accessed elsewhere during the call; `config` is NULL or points to a readable
/// `gvf_dcf_config`, not overlapping the state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_init(
    state: *mut State,
    own_id: u8,
    config: *const Config,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract; every bit pattern is a valid `State` (plain data), and
        // `reset` writes only on success.
        let state = unsafe { borrow_mut(state) }?;
        // SAFETY: readable per the contract, by its size.
        unsafe { with_versioned(config, |config| Ok(state.reset(own_id, config)?)) }?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Replaces the configuration. Refused (and the old one kept) if a value is out of range
/// (`GVF_DCF_STATUS_INVALID_CONFIG`), if it would break `r - pi k N >= 1 m` for the registered
/// neighbours (`GVF_DCF_STATUS_CONFINEMENT`), or if `max_neighbors` is below the number registered
/// (`GVF_DCF_STATUS_TABLE_FULL`).
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call; `config` is
/// NULL or points to a readable `gvf_dcf_config`, not overlapping the state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_set_config(
    state: *mut State,
    config: *const Config,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        let state = unsafe { borrow_mut(state) }?;
        // SAFETY: readable per the contract, by its size; read in place (no copy of it on the
        // stack) when it is this version.
        unsafe { with_versioned(config, |config| Ok(state.set_config(config)?)) }?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Copies the current configuration to `config_out`.
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `config_out` is NULL or points to a
/// readable and writable `gvf_dcf_config` whose `struct_size` is set.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_config(
    state: *const State,
    config_out: *mut Config,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: readable and writable per the contract.
        let out = unsafe { out_versioned(config_out) }?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        state.check_initialized()?;
        // This version's size whatever a state overwritten by hand holds: the caller's struct is that.
        let config = Config {
            struct_size: Config::STRUCT_SIZE,
            ..*state.config()
        };
        // SAFETY: checked by out_versioned; writable per the contract.
        unsafe { out.write(config) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Makes the state fly circles of nominal radius `radius_m` (`gvf_dcf_step`), keeping the neighbours
/// and every other setting (the state of `gvf_dcf_init` flies circles already). Refused, and nothing
/// changed: `GVF_DCF_STATUS_NOT_FINITE`, `GVF_DCF_STATUS_INVALID_CONFIG` (outside `[1, 10000]`),
/// `GVF_DCF_STATUS_CONFINEMENT` (`r - pi k N >= 1 m` for the registered neighbours).
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_set_circle(state: *mut State, radius_m: f32) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.set_shape(Shape::Circle, radius_m)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Makes the state fly ellipses (`gvf_dcf_step_ellipse`): the nominal one has semi-axes `a_m` (along
/// east before the rotation) and `b_m`, turned clockwise by `alpha_rad` (radians, as Paparazzi's GVF
/// ellipse `gvf_ellipse_wp`); the formation scales it (`a + u`, `(b / a)(a + u)`). The aspect and
/// rotation are tabulated here, once (an arc-length table of `GVF_DCF_ELLIPSE_TABLE_LEN` steps in
/// the state); `config.radius_m` becomes `a_m`, the neighbours and every other setting stay.
/// Refused, and nothing changed: `GVF_DCF_STATUS_NOT_FINITE`, `GVF_DCF_STATUS_INVALID_CONFIG`
/// (a semi-axis outside `[1, 10000]`, or `b / a` outside `[GVF_DCF_MIN_ASPECT,
/// GVF_DCF_MAX_ASPECT]`), `GVF_DCF_STATUS_CONFINEMENT` (`min(1, b/a)(a - pi k N) >= 1 m` for the
/// registered neighbours).
///
/// # Safety
/// `state` is NULL or points to a `gvf_dcf_state` not accessed elsewhere during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_set_ellipse(
    state: *mut State,
    a_m: f32,
    b_m: f32,
    alpha_rad: f32,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: per the contract.
        unsafe { borrow_mut(state) }?.set_ellipse(a_m, b_m, alpha_rad)?;
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the state's shape (`GVF_DCF_SHAPE_CIRCLE` or `GVF_DCF_SHAPE_ELLIPSE`) to `shape_out`; a
/// state overwritten by hand with another value gets it back, and every call that flies a shape
/// refuses that state with `GVF_DCF_STATUS_SHAPE_MISMATCH`.
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `shape_out` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_shape(
    state: *const State,
    shape_out: *mut u32,
) -> gvf_dcf_status {
    run(|| {
        let out = out_ptr(shape_out)?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        state.check_initialized()?;
        // The tag as stored: a value no setter writes (a state overwritten by hand) is reported as
        // it is, and every call that flies refuses it (`GVF_DCF_STATUS_SHAPE_MISMATCH`).
        let kind = state.track_store().shape_tag();
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe { write(out, kind) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the radius of the confinement disc about the centre for `neighbors` neighbours on the
/// state's shape and configuration to `radius_out` `[m]`: the largest distance from the centre of
/// the largest member the formation can command, `outer(r + pi k N)` (a circle: `r + pi k N`; an
/// ellipse: `max(1, b/a)(a + pi k N)`). No commanded member ever leaves it.
/// `GVF_DCF_STATUS_OUT_OF_RANGE` for `neighbors > GVF_DCF_MAX_NEIGHBORS`.
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `radius_out` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_confinement_radius(
    state: *const State,
    neighbors: u32,
    radius_out: *mut f32,
) -> gvf_dcf_status {
    run(|| {
        let out = out_ptr(radius_out)?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        let neighbors =
            usize::try_from(neighbors).map_err(|_| Refused(GVF_DCF_STATUS_OUT_OF_RANGE))?;
        let radius_m = state.confinement_radius_m(neighbors)?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe { write(out, radius_m) };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes the radius of the confinement disc `r + pi k N` of a circle formation for `neighbors`
/// neighbours under `config` to `radius_out` `[m]`: no aircraft's radius command ever leaves it
/// (`gvf_dcf_get_confinement_radius` gives it for a state's shape).
///
/// # Safety
/// `config` is NULL or readable; `radius_out` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_confinement_radius(
    config: *const Config,
    neighbors: u32,
    radius_out: *mut f32,
) -> gvf_dcf_status {
    run(|| {
        let out = out_ptr(radius_out)?;
        // SAFETY: readable per the contract.
        let config = unsafe { read_versioned(config) }?;
        config.validate()?;
        let neighbors =
            usize::try_from(neighbors).map_err(|_| Refused(GVF_DCF_STATUS_OUT_OF_RANGE))?;
        if neighbors > MAX_NEIGHBORS {
            return Err(Refused(GVF_DCF_STATUS_OUT_OF_RANGE));
        }
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe {
            write(
                out,
                confinement_radius_m(&CircleFamily, config.radius_m, config.gain_k, neighbors),
            )
        };
        Ok(GVF_DCF_STATUS_OK)
    })
}

/// Writes this aircraft's id (the `own_id` of `gvf_dcf_init`) to `own_id_out`.
///
/// # Safety
/// `state` is NULL or points to a readable `gvf_dcf_state`; `own_id_out` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_get_own_id(
    state: *const State,
    own_id_out: *mut u8,
) -> gvf_dcf_status {
    run(|| {
        let out = out_ptr(own_id_out)?;
        // SAFETY: readable per the contract.
        let state = unsafe { borrow(state) }?;
        state.check_initialized()?;
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe { write(out, state.own_id()) };
        Ok(GVF_DCF_STATUS_OK)
    })
}
