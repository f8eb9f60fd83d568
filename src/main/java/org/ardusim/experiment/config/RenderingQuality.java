package org.ardusim.experiment.config;

/** How the GUI map draws (key {@code gui.renderingQuality}); the paper's levels RQ1..RQ4 (its section 4.1.1). */
public enum RenderingQuality {
    /** RQ1: lowest level, maximum performance. */
    RQ1,
    /** RQ2: fonts smoothed (font antialiasing). */
    RQ2,
    /** RQ3: RQ2 and lines smoothed with sub-pixel accuracy. */
    RQ3,
    /** RQ4: RQ3 and alpha blending optimised for quality. */
    RQ4
}
