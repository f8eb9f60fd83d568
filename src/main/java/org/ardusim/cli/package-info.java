/**
 * The entry point and the roles, one picocli subcommand each: {@code gui}, {@code run}, {@code batch},
 * {@code vehicles}, {@code uav}, {@code companion}. The experiment's flags are declared once
 * ({@link org.ardusim.cli.ExperimentFlags}, with {@code --config} in {@link org.ardusim.cli.ConfigFlags}) and
 * shared by {@code run}, {@code batch} and {@code gui}. Bad input is one line on standard error and a non-zero
 * exit, never a stack trace.
 *
 * <p>May import every package below it. Only {@link org.ardusim.cli.GuiCommand} imports {@code gui} (it opens
 * the simulator's and the companion's windows); the rest of {@code cli} is plain logic over {@code experiment},
 * {@code vehicle} and {@code sitl} (a layering test checks it).
 */
package org.ardusim.cli;
