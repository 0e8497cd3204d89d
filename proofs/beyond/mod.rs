//! Checks the paper does not make: of the model itself, and of rotors the
//! paper's theorems do not cover (mistuned, unevenly spaced, damped).
//!
//! - [`conservation`]: the free nonlinear model conserves the inertial
//!   energy and the angular momentum about the bearing centre (claim
//!   x-conservation), in the small-vibration regime it states.
//! - [`damping`]: the damping matrices of Eq. (8)'s extension are the
//!   derivatives of the dampers' physical forces (claim x-damping).
//! - [`mode_counts`]: how many rotational, translational and absorber modes
//!   a layout of balanced groups has (claim x-mode-counts).
//! - [`mode_purity`]: the modes of a layout with one group mistuned depart
//!   from the three types linearly in the mistuning (claim x-mode-purity).
//! - [`uneven_types`]: a balanced group spaced unevenly keeps the three
//!   types and their counts exactly, at any spacing error (claim
//!   x-uneven-types).
//! - [`offset_modes`]: one absorber off its place unbalances the layout;
//!   its modes about the relative equilibrium depart from the three types
//!   linearly in the displacement (claim x-offset-modes).
//! - [`rotational_orders`]: the rotational modes sit at orders of the
//!   speed that do not depend on it (claim x-rotational-orders).
//! - [`dissimilar_loads`]: the net loads of substructures that are not
//!   all alike (one heavier, lagging or off its place) are the ideal
//!   cyclic sums plus the discrete Fourier transform of the deviations
//!   over the substructures (claim x-dissimilar-loads).
//! - [`mistuning`]: a tuned group whose orders spread leaves a rotor
//!   residual linear in the spread (claim x-mistuning).
//! - [`order_one`]: the order-1 force the printed Eqs. (4)-(5) omit is the
//!   static deflection of the bearing, which no absorber tuning cancels
//!   (claim x-order-one).
//! - [`damped_limit`]: with damping, a tuned group of three or more leaves
//!   a rotor residual proportional to the damping ratio, with slopes in
//!   closed form (claim x-damped-limit).
//! - [`damped_modes`]: light damping sets each well-separated mode's decay
//!   rate from the undamped mode, the gyroscopic and circulatory terms
//!   included (claim x-damped-modes).
//! - [`circular_detuning`]: a circular-path absorber's order falls with its
//!   amplitude as `1 - theta_0^2 / 16` (claim x-circular-detuning).
//! - [`time_domain`]: the damped nonlinear model driven by the
//!   substructure loads settles on the linear steady state at small
//!   amplitude (claim x-time-domain).
//! - [`drive_drift`]: under a constant drive torque the rotation drifts at
//!   the second-order mean torques of the load force at the whirling rotor
//!   centre and of the bearing damper (claim x-drive-drift).
//! - [`large_amplitude`]: at large swings a group tuned to the order on a
//!   circular path lets the rotor's vibration back as the path's
//!   first-order detuning predicts (claim x-large-amplitude).
//! - [`imbalance`]: one absorber of a tuned group heavier or off its place
//!   leaves a residual at the group's order, of first order, of second
//!   order or not vanishing, by the group's parity (claim x-imbalance).

pub mod circular_detuning;
pub mod conservation;
pub mod damped_limit;
pub mod damped_modes;
pub mod damping;
pub mod dissimilar_loads;
pub mod drive_drift;
pub mod imbalance;
pub mod large_amplitude;
pub mod mistuning;
pub mod mode_counts;
pub mod mode_purity;
pub mod offset_modes;
pub mod order_one;
pub mod rotational_orders;
pub mod time_domain;
pub mod uneven_types;
