/**
 * The experiment: its lifecycle ({@link org.ardusim.experiment.ExperimentState}, the transition table, and
 * {@link org.ardusim.experiment.ExperimentStateMachine}), how it is observed
 * ({@link org.ardusim.experiment.ExperimentListener}, {@link org.ardusim.experiment.ExperimentProgress}), and in
 * sub-packages its configuration ({@code config}), the UAV collision detector ({@code collision}) and the results
 * folder ({@code results}). {@link org.ardusim.experiment.ExperimentRunner} drives the vehicles, the
 * controllers, the radio and the protocol through the lifecycle and writes the results folder.
 *
 * <p>May import: {@code org.ardusim.mission}, Gson, SLF4J and the JDK; the runner adds {@code protocol},
 * {@code copter}, {@code link}, {@code radio}, {@code vehicle}, {@code sitl} and logback (for run.log). Never {@code gui} or {@code cli}: they use this.
 */
package org.ardusim.experiment;
