package org.ardusim.radio;

/** Thrown to callers of a {@link Radio} that was closed before or while they waited. */
public final class RadioClosedException extends IllegalStateException {
    public RadioClosedException(String message) {
        super(message);
    }
}
