package org.ardusim.gui;

import javax.swing.JComponent;

/**
 * The seam through which a protocol offers its own options panel in the configuration dialog (the protocol SPI
 * provides one; {@link JsonOptionsEditor} is the fallback: the options as JSON text). The dialog validates what
 * {@link #optionsJson()} returns as the {@code protocol.options} key and shows the problem beside the panel.
 */
public interface ProtocolOptionsEditor {

    /** The panel to show under the protocol name. */
    JComponent component();

    /** Shows these options (a JSON object as text, e.g. {@code {"speedMps": 5}}). */
    void setOptionsJson(String json);

    /** The options as edited, as JSON object text (not necessarily valid: the dialog checks it). */
    String optionsJson();

    /** Calls {@code onChange} whenever the user edits something. */
    void onChange(Runnable onChange);
}
