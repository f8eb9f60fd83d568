/**
 * Stored mission items and mission sequencing (current item, DO_JUMP counters, and, as ArduPilot, the DO commands
 * between two navigation items run when the first completes).
 */
package org.ardusim.vehicle.mission;
