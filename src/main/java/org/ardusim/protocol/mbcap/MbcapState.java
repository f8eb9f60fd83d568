package org.ardusim.protocol.mbcap;

/**
 * The states of one UAV under MBCAP.
 * <ul>
 * <li>{@code NORMAL}: flying its mission, watching for risks;</li>
 * <li>{@code STAND_STILL}: a risk was found: braked and hovering, waiting for the other UAV;</li>
 * <li>{@code MOVING_ASIDE}: the lower-priority UAV is on the other's predicted path: moving to a safe place;</li>
 * <li>{@code GO_ON_PLEASE}: the lower-priority UAV is safe and tells the other to pass;</li>
 * <li>{@code OVERTAKING}: the higher-priority UAV resumes its mission and passes;</li>
 * <li>{@code EMERGENCY_LAND}: the conflict could not be solved in time: landing.</li>
 * </ul>
 */
public enum MbcapState { NORMAL, STAND_STILL, MOVING_ASIDE, GO_ON_PLEASE, OVERTAKING, EMERGENCY_LAND }
