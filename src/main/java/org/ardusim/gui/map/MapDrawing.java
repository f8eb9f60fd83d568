package org.ardusim.gui.map;

/**
 * Something a protocol draws on the map (mbcap its predicted paths, followme its formation slots), called on
 * the event thread at each repaint with a {@link MapPen}. It must be quick and must read only immutable data
 * (its own snapshot), never wait for simulation threads. A drawing that throws is skipped for that frame and
 * logged once.
 */
@FunctionalInterface
public interface MapDrawing {

    void draw(MapPen pen);
}
