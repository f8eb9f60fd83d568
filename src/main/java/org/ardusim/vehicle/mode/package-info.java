/** Flight modes, one class each (init / run / exit, capability questions), the ModeSwitcher and the navigation helpers. */
package org.ardusim.vehicle.mode;
