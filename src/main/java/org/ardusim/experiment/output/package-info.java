/**
 * A run's results folder (docs/results.md): {@link org.ardusim.experiment.output.ResultsFolder} (unique name,
 * written as {@code <name>.incomplete/} and renamed when whole), {@link org.ardusim.experiment.output.ResultsWriter}
 * and one class per file format (path CSV, KML, ns-2, BonnMotion, summary JSON, text report), fed with neutral
 * records the runner fills from telemetry and the radio: {@link org.ardusim.experiment.output.PathSample},
 * {@link org.ardusim.experiment.output.RunSummary}, {@link org.ardusim.experiment.output.RadioStatistics}.
 * Per-UAV figures come from {@link org.ardusim.experiment.output.FlightStatistics} (pure). The pictures: which a run
 * has and from what, {@link org.ardusim.experiment.output.RunPlots} (drawn by {@code org.ardusim.plot}, into
 * {@code plots/}); the pages, {@link org.ardusim.experiment.output.ReportHtml} and a batch's
 * {@link org.ardusim.experiment.output.BatchIndexHtml}. A batch's {@code index.csv} and {@code index.json}:
 * {@link org.ardusim.experiment.output.BatchIndex}; shards put back together:
 * {@link org.ardusim.experiment.output.BatchMerge}.
 *
 * <p>May import: {@code org.ardusim.experiment.config}, {@code org.ardusim.experiment.collision},
 * {@code org.ardusim.mission} (missions KML), {@code org.ardusim.plot} (the pictures), Gson and the JDK.
 */
package org.ardusim.experiment.output;
