/**
 * The control channel between the PC companion and real UAVs: authenticated UDP broadcast datagrams on their own
 * port (status beacons from the UAVs, setup/start/emergency commands from the companion). Depends on
 * {@code experiment} (the runner's seams) and nothing above it.
 */
package org.ardusim.experiment.remote;
