/**
 * Airframe physics (point mass, SITL's frame drag, wind, battery, ArduCopter's position controller) and kinematic
 * shaping as ArduPilot's (the position controller's target, square-root controller, snap-limited S-curve legs, spline
 * legs). Mutable per-vehicle objects, no static state, nothing allocated per step. No MAVLink.
 */
package org.ardusim.vehicle.dynamics;
