//! Every call the harness makes, one module per family; each call is one [`Call`] (its decoder and
//! encoder made by `call!` from the variant's fields) beside its harness step, and [`CALLS`] lists
//! them by tag.

use crate::op::Call;

pub(crate) mod estimator;
pub(crate) mod gvf;
pub(crate) mod link;
pub(crate) mod shape;
pub(crate) mod state;
pub(crate) mod tick;
pub(crate) mod wind;

/// Every call by tag (`CALLS[op.tag()]`; the tests check that each entry decodes its own tag).
pub(crate) const CALLS: &[Call] = &[
    state::INIT,
    state::SET_CONFIG,
    state::GET_CONFIG,
    state::REGISTER,
    state::CLEAR,
    state::REG_TABLE,
    state::RECEIVE,
    tick::STEP,
    state::COUNT,
    state::GET_NEIGHBOR,
    gvf::CIRCLE,
    gvf::ELLIPSE,
    gvf::CONFINEMENT,
    gvf::VELOCITY,
    gvf::STATUS_NAME,
    gvf::INIT_STRUCT,
    shape::SET_ELLIPSE,
    shape::SET_CIRCLE,
    shape::GET_SHAPE,
    tick::STEP_ELLIPSE,
    shape::STATE_CONFINEMENT,
    wind::SET_WIND,
    wind::GET_WIND,
    wind::SET_WIND_BOUND,
    wind::GET_WIND_BOUND,
    tick::STEP_WIND,
    link::SET_LINK,
    link::GET_LINK,
    link::RECEIVE_GATED,
    estimator::ESTIMATOR_INIT,
    estimator::ESTIMATOR_UPDATE,
    estimator::ESTIMATOR_GET,
    estimator::ESTIMATOR_LAP,
    wind::GET_WIND_CENTER,
];
