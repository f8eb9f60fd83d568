package org.ardusim.experiment;

/**
 * What a run does when a port of its vehicles' block ({@code uavs.basePort}, {@link PortBlocks}) is busy.
 */
public enum PortRule {
    /**
     * Take the next free block and say so in one line ({@code port 5760 busy: vehicles on 5800, 5810, …}): the
     * roles that own their vehicles ({@code run}, {@code batch}, {@code gui}), where nobody outside the run needs
     * to reach them. The default.
     */
    NEXT_FREE_BLOCK,
    /**
     * Use {@code uavs.basePort} exactly; a busy port fails the run before anything flies, naming the port: the
     * {@code --base-port} flag, given because someone (a ground station) connects there.
     */
    PINNED
}
