/**
 * The experiment configuration: {@link org.ardusim.experiment.config.ExperimentConfig} (immutable, JSON via Gson,
 * dotted-key overrides, validation), every key declared once in {@link org.ardusim.experiment.config.ConfigKeys}
 * (name, type, default, range, unit, doc) and docs/config.md generated from them by
 * {@link org.ardusim.experiment.config.ConfigDocs}. Problems are one-line messages naming the key
 * ({@link org.ardusim.experiment.config.ConfigException}).
 *
 * <p>May import: {@code org.ardusim.mission} (mission options and geodesy types), {@code org.ardusim.time} (the one
 * speed-up limit), Gson and the JDK.
 */
package org.ardusim.experiment.config;
