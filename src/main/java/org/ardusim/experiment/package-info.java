/**
 * The experiment: its lifecycle ({@link org.ardusim.experiment.ExperimentState}, the transition table, and
 * {@link org.ardusim.experiment.ExperimentStateMachine}), how it is observed
 * ({@link org.ardusim.experiment.ExperimentListener}, {@link org.ardusim.experiment.ExperimentProgress}), and in
 * sub-packages its configuration ({@code config}), the UAV collision detector ({@code collision}) and the results
 * folder ({@code results}). The runner that drives vehicles, controllers and protocols through the lifecycle sits
 * here too (later).
 *
 * <p>May import: {@code org.ardusim.mission}, Gson, SLF4J and the JDK; the runner will add {@code protocol},
 * {@code copter}, {@code radio}, {@code vehicle} and {@code sitl}. Never {@code gui} or {@code cli}: they use this.
 */
package org.ardusim.experiment;
