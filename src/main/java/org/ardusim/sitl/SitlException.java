package org.ardusim.sitl;

/** A SITL launch problem, with a message a person can act on (missing binary, port in use, early exit). */
public final class SitlException extends Exception {
    public SitlException(String message) {
        super(message);
    }

    public SitlException(String message, Throwable cause) {
        super(message, cause);
    }
}
