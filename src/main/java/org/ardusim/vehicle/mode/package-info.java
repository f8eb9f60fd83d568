/**
 * Flight modes, one class each (init / run / exit, capability questions), the ModeSwitcher and the navigation helpers
 * (waypoint legs, circling, return to launch, landing) that move the position controller's target.
 */
package org.ardusim.vehicle.mode;
