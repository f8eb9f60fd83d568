/**
 * The control channel between the PC companion and real UAVs: authenticated UDP broadcast datagrams on their own
 * port (status beacons from the UAVs, setup/start/emergency commands from the companion). Depends on
 * {@code experiment} (the runner's seams) and nothing above it.
 *
 * <p>{@link org.ardusim.experiment.remote.CompanionStation} is the companion's end,
 * {@link org.ardusim.experiment.remote.UavControlEndpoint} a UAV's; the bytes are described field by field in
 * {@code ControlWire}, the authentication in {@link org.ardusim.experiment.remote.ControlKey}. Commands carry the
 * companion's session and a sequence number: a UAV acts on each once, acknowledges it in its status beacon, and
 * ignores older ones; the companion resends a command until every target acknowledged it.
 * {@link org.ardusim.experiment.remote.CompanionRules} holds what the companion's two faces (the GUI window and the
 * headless console) agree on: who is present, when Setup and Start make sense, and the texts they print.
 */
package org.ardusim.experiment.remote;
