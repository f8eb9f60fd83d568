/**
 * The UAV side of ArduSim: {@link org.ardusim.copter.Copter}, the command API of the paper's Table 1 for
 * protocol code, and {@link org.ardusim.copter.Controller}, the state machine ({@link
 * org.ardusim.copter.ControllerState}) that drives one flight controller over one link and publishes an
 * immutable {@link org.ardusim.copter.Telemetry} snapshot; {@link org.ardusim.copter.MissionHelper} for
 * the usual mission sequence, verified with {@link org.ardusim.copter.ArduCopterMissionRules} (what ArduCopter
 * keeps of each mission item). The MAVLink sub-protocols (commands, parameters, missions) are package-private
 * work-item state machines beside the Controller ({@code Transfer} and its subclasses).
 *
 * <p>May import: {@code org.ardusim.link}, {@code org.ardusim.mavlink}, {@code org.ardusim.mission}
 * (geodesy), {@code org.ardusim.time} (the blocking forms wait through the loop's experiment clock). Never {@code vehicle}, {@code sitl}, GUI or radio code: the same Controller drives SITL, the
 * embedded fleet and a real Pixhawk.
 */
package org.ardusim.copter;
