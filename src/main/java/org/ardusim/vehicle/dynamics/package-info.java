/** Airframe physics (point mass, drag, wind, battery) and kinematic shaping (S-curves, square-root controller). No MAVLink. */
package org.ardusim.vehicle.dynamics;
