/** Stored mission items and mission sequencing (current item, DO_JUMP counters, DO commands started with a NAV command). */
package org.ardusim.vehicle.mission;
