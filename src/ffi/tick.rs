//! The tick entries: `gvf_dcf_step`, `gvf_dcf_step_ellipse`, `gvf_dcf_step_wind`, and the tick structs' initialisers.

use super::*;

/// Initialises `input_out`: its `struct_size`, every value 0.
///
/// # Safety
/// `input_out` is NULL or points to writable memory for a `gvf_dcf_tick_input`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_tick_input_init(input_out: *mut TickInput) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(input_out) }
}

/// Initialises `output_out`: its `struct_size`, every value 0.
///
/// # Safety
/// `output_out` is NULL or points to writable memory for a `gvf_dcf_tick_output`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_tick_output_init(output_out: *mut TickOutput) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(output_out) }
}

/// One navigation tick of a state flying circles: the formation step on the aircraft's phase about
/// the centre, then the GVF tracker on the commanded circle. Writes `output_out` and returns
/// `GVF_DCF_STATUS_OK`, or `GVF_DCF_STATUS_DEGENERATE` with the safe command (wings level) at the
/// centre or without ground speed. Any other status writes nothing: keep the previous command
/// (`GVF_DCF_STATUS_SHAPE_MISMATCH`: the state flies ellipses, call `gvf_dcf_step_ellipse`).
///
/// # Safety
/// `state` and `input` are NULL or point to readable values; `output_out` is NULL or points to a
/// readable and writable `gvf_dcf_tick_output` whose `struct_size` is set, and overlaps neither.
#[unsafe(no_mangle)]
#[inline(never)]
pub unsafe extern "C" fn gvf_dcf_step(
    state: *const State,
    input: *const TickInput,
    output_out: *mut TickOutput,
) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { step_with::<SHAPE_CIRCLE, false>(state, input, output_out) }
}

/// One navigation tick of a state flying ellipses (`gvf_dcf_set_ellipse`): `gvf_dcf_step` on the
/// commanded ellipse, the phase being the share of its perimeter (it advances uniformly at constant
/// speed; scaled ellipses share it). `radius_command_m` is the commanded semi-axis `a + u` (the
/// other is `(b / a) (a + u)`). `GVF_DCF_STATUS_SHAPE_MISMATCH` on a state flying circles.
///
/// # Safety
/// As `gvf_dcf_step`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_step_ellipse(
    state: *const State,
    input: *const TickInput,
    output_out: *mut TickOutput,
) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { step_with::<SHAPE_ELLIPSE, false>(state, input, output_out) }
}

/// Why a tick was refused before it ran: a struct size, else the state (uninitialised, or flying
/// the other shape).
#[cold]
#[inline(never)]
fn step_refusal(sizes: u32, state: &State) -> Error {
    match check_size(sizes, 0) {
        Err(error) => error,
        Ok(()) => state.not_flying(),
    }
}

/// The body of the tick functions, for the state's tick on `SHAPE` (a constant: each function
/// links its shape's tick only).
///
/// # Safety
/// As `gvf_dcf_step`.
#[inline(always)]
unsafe fn step_with<const SHAPE: u32, const WIND: bool>(
    state: *const State,
    input: *const TickInput,
    output_out: *mut TickOutput,
) -> gvf_dcf_status {
    run(|| {
        check_pointers([
            Pointer::of(state),
            Pointer::of(input),
            Pointer::of(output_out.cast_const()),
        ])?;
        // SAFETY: checked non-NULL and aligned; readable, and writable for the output, per the
        // contract, and the output is not accessed elsewhere during the call. Every bit pattern
        // is a valid value of these plain-data types. The output is written only on success
        // (step_into), in place, field by field: no copy of the whole output.
        let (state, input, out) = unsafe { (&*state, &*input, &mut *output_out) };
        // Both sizes, the state's magic number and its shape in one test: one branch on the
        // tick's path; which one failed is worked out off it.
        let sizes = (input.struct_size ^ TickInput::STRUCT_SIZE)
            | (out.struct_size ^ TickOutput::STRUCT_SIZE);
        if sizes | state.flying_bits(SHAPE) != 0 {
            return Err(step_refusal(sizes, state).into());
        }
        let degenerate = if SHAPE == SHAPE_ELLIPSE {
            state.step_ellipse_checked(input, out)
        } else if WIND {
            if !state.wind_active() {
                // No wind: the circle tick itself, called (it is out of line), so that its code is
                // linked once in a firmware that flies both.
                // SAFETY: the pointers were checked above; forwarded from the contract.
                return Ok(unsafe { gvf_dcf_step(state, input, output_out) });
            }
            state.step_wind_phase_checked(input, out)
        } else {
            state.step_circle_checked(input, out)
        }?;
        Ok(status_of_tracked(degenerate))
    })
}

/// The wind-aware tick of a state flying circles: as `gvf_dcf_step`, but the circle of radius
/// `S = r + u` is flown with its centre moved by `(|w| / v) S` across the wind of
/// `gvf_dcf_set_wind` (`gvf_dcf_get_wind_center`), towards the side the aircraft flies downwind (its
/// fast side; the slow, upwind side comes nearer the input's centre), on which the phase (the polar
/// angle about the input's centre, as in calm air, sent in `DCF_THETA`) advances at nearly one rate
/// all the way round: a spread formation holds in wind. Neighbours are predicted at that rate's mean. Without a
/// wind (none set, a bound of 0, an airspeed below 1 m/s) it is `gvf_dcf_step` exactly. Every
/// aircraft of a formation must fly this tick, with (nearly) the same wind. The confinement disc is
/// `(r + pi k N)(1 + bound)`. Refusals as `gvf_dcf_step`.
///
/// # Safety
/// As `gvf_dcf_step`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_step_wind(
    state: *const State,
    input: *const TickInput,
    output_out: *mut TickOutput,
) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { step_with::<SHAPE_CIRCLE, true>(state, input, output_out) }
}
