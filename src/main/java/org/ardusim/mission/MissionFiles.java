package org.ardusim.mission;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Loads the missions of an experiment from what the user names: a {@code .waypoints} file (one mission), a
 * {@code .kml} file (one mission per LineString), or a folder — its {@code .waypoints} files, one per UAV in
 * file-name order, or else its single {@code .kml}. Stateless; thread-safe.
 */
public final class MissionFiles {
    private static final Logger LOG = LoggerFactory.getLogger(MissionFiles.class);

    private MissionFiles() {
    }

    /**
     * The missions of a file or folder, in UAV order.
     *
     * @throws NoSuchFileException    when nothing exists at {@code fileOrFolder}
     * @throws MissionFormatException when a file is malformed, of an unknown type, or the folder holds none
     */
    public static List<Mission> load(Path fileOrFolder) throws IOException, MissionFormatException {
        if (!Files.exists(fileOrFolder)) {
            throw new NoSuchFileException(fileOrFolder.toString(), null, "no such mission file or folder");
        }
        List<Mission> missions;
        if (Files.isDirectory(fileOrFolder)) {
            missions = loadFolder(fileOrFolder);
        } else {
            missions = loadFile(fileOrFolder);
        }
        LOG.debug("{}: {} mission(s)", fileOrFolder, missions.size());
        return missions;
    }

    private static List<Mission> loadFile(Path file) throws IOException, MissionFormatException {
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (name.endsWith(WaypointsFile.EXTENSION)) {
            return List.of(WaypointsFile.read(file));
        }
        if (name.endsWith(KmlFile.EXTENSION)) {
            return KmlFile.read(file);
        }
        throw new MissionFormatException(file.toString(), 0,
                "unknown mission file type: expected a .waypoints (QGC WPL 110) or .kml file");
    }

    private static List<Mission> loadFolder(Path folder) throws IOException, MissionFormatException {
        List<Path> waypoints = new ArrayList<>();
        List<Path> kml = new ArrayList<>();
        try (Stream<Path> s = Files.list(folder)) {
            for (Path p : s.sorted().toList()) {
                String n = p.getFileName().toString().toLowerCase(Locale.ROOT);
                if (Files.isRegularFile(p) && n.endsWith(WaypointsFile.EXTENSION)) {
                    waypoints.add(p);
                } else if (Files.isRegularFile(p) && n.endsWith(KmlFile.EXTENSION)) {
                    kml.add(p);
                }
            }
        }
        if (!waypoints.isEmpty()) {
            List<Mission> missions = new ArrayList<>();
            for (Path p : waypoints) {
                missions.add(WaypointsFile.read(p));
            }
            return List.copyOf(missions);
        }
        if (kml.size() == 1) {
            return KmlFile.read(kml.get(0));
        }
        if (kml.isEmpty()) {
            throw new MissionFormatException(folder.toString(), 0,
                    "no mission in the folder: expected .waypoints files (one per UAV) or one .kml file");
        }
        throw new MissionFormatException(folder.toString(), 0, "expected one .kml file in the folder, found "
                + kml.size() + ": " + kml.stream().map(p -> p.getFileName().toString()).toList());
    }
}
