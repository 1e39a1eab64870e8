//! The plain GVF orbits (no formation) and the course-to-velocity helper.

use super::*;

/// Writes the default plain-orbit gains (those of `gvf_dcf_config_default`: ke = kn = 1, s = +1,
/// roll limit 0.7 rad) and the `struct_size` to `params_out`.
///
/// # Safety
/// `params_out` is NULL or points to writable memory for a `gvf_dcf_gvf_params`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_gvf_params_default(params_out: *mut GvfParams) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(params_out) }
}

/// Initialises `ellipse_out`: its `struct_size`, every value 0 (set the semi-axes: 0 m is refused).
///
/// # Safety
/// `ellipse_out` is NULL or points to writable memory for a `gvf_dcf_ellipse`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_ellipse_init(ellipse_out: *mut EllipseParams) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(ellipse_out) }
}

/// Initialises `output_out`: its `struct_size`, every value 0.
///
/// # Safety
/// `output_out` is NULL or points to writable memory for a `gvf_dcf_gvf_output`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_gvf_output_init(output_out: *mut GvfOutput) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(output_out) }
}

/// A plain GVF circle of `radius_m` around (`center_east_m`, `center_north_m`), for standby orbits.
/// Writes `output_out` and returns `GVF_DCF_STATUS_OK` or `GVF_DCF_STATUS_DEGENERATE` (safe command).
///
/// # Safety
/// `params` and `vehicle` are NULL or readable; `output_out` is NULL or points to a readable and
/// writable `gvf_dcf_gvf_output` whose `struct_size` is set.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_gvf_circle(
    params: *const GvfParams,
    center_east_m: f32,
    center_north_m: f32,
    radius_m: f32,
    vehicle: *const Vehicle,
    output_out: *mut GvfOutput,
) -> gvf_dcf_status {
    // The circle is the ellipse with a = b, not turned: the same path, the same checks in the
    // same order (the output, the gains, then the vehicle; the radius is checked as the semi-axes).
    let ellipse = EllipseParams::circle(center_east_m, center_north_m, radius_m);
    // SAFETY: forwarded; the ellipse is a local, readable.
    unsafe { plain_orbit(params, &ellipse, vehicle, output_out) }
}

/// A plain GVF ellipse, for standby orbits. Writes `output_out` and returns `GVF_DCF_STATUS_OK` or
/// `GVF_DCF_STATUS_DEGENERATE` (safe command). Semi-axes below 1 m are refused
/// (`GVF_DCF_STATUS_INVALID_CONFIG`), where upstream silently flies 60 m.
///
/// # Safety
/// `params`, `ellipse` and `vehicle` are NULL or readable; `output_out` is NULL or points to a
/// readable and writable `gvf_dcf_gvf_output` whose `struct_size` is set.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_gvf_ellipse(
    params: *const GvfParams,
    ellipse: *const EllipseParams,
    vehicle: *const Vehicle,
    output_out: *mut GvfOutput,
) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { plain_orbit(params, ellipse, vehicle, output_out) }
}

/// The body of `gvf_dcf_gvf_ellipse`, which `gvf_dcf_gvf_circle` shares (out of line: one copy).
///
/// # Safety
/// As `gvf_dcf_gvf_ellipse`.
#[inline(never)]
unsafe fn plain_orbit(
    params: *const GvfParams,
    ellipse: *const EllipseParams,
    vehicle: *const Vehicle,
    output_out: *mut GvfOutput,
) -> gvf_dcf_status {
    run(|| {
        // SAFETY: readable and writable per the contract.
        let out = unsafe { out_versioned(output_out) }?;
        // SAFETY: readable per the contract.
        let (params, ellipse, vehicle) = unsafe {
            (
                read_versioned(params)?,
                read_versioned(ellipse)?,
                read(vehicle)?,
            )
        };
        // SAFETY: checked by out_versioned; writable per the contract, and not accessed elsewhere
        // during the call; written only on success.
        let degenerate =
            unsafe { out.fill(|out| Ok(gvf_ellipse_into(&params, &ellipse, &vehicle, out)?)) }?;
        Ok(status_of_tracked(degenerate))
    })
}

/// The ENU ground velocity for a ground speed `speed_mps` and a course `course_rad` (clockwise from
/// north, as `stateGetHorizontalSpeedDir_f()` gives it): east = v sin(course), north = v cos(course).
///
/// # Safety
/// `east_out` and `north_out` are NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_velocity_from_course(
    speed_mps: f32,
    course_rad: f32,
    east_out: *mut f32,
    north_out: *mut f32,
) -> gvf_dcf_status {
    run(|| {
        let (east, north) = (out_ptr(east_out)?, out_ptr(north_out)?);
        if !(speed_mps.is_finite() && course_rad.is_finite()) {
            return Err(Refused(GVF_DCF_STATUS_NOT_FINITE));
        }
        let (sin_course, cos_course) = sin_cos(course_rad);
        // SAFETY: checked by out_ptr; writable per the contract.
        unsafe {
            write(east, speed_mps * sin_course);
            write(north, speed_mps * cos_course);
        }
        Ok(GVF_DCF_STATUS_OK)
    })
}
