package org.ardusim.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.Window;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.ExecutionException;
import java.util.function.Function;
import java.util.function.Predicate;
import javax.swing.BorderFactory;
import javax.swing.Box;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTabbedPane;
import javax.swing.JTextField;
import javax.swing.SwingConstants;
import javax.swing.SwingWorker;
import javax.swing.UIManager;
import javax.swing.event.DocumentEvent;
import javax.swing.event.DocumentListener;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.ardusim.experiment.ExperimentChecks;
import org.ardusim.experiment.config.ConfigException;
import org.ardusim.experiment.config.ConfigKey;
import org.ardusim.experiment.config.ConfigKeys;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.gui.map.LatestSnapshot;
import org.ardusim.gui.map.MapSnapshot;
import org.ardusim.gui.map.MapView;
import org.ardusim.gui.map.PlannedPath;
import org.ardusim.gui.map.TileSource;
import org.ardusim.mission.Mission;
import org.ardusim.mission.MissionFiles;
import org.ardusim.mission.MissionFormatException;
import org.ardusim.mission.geo.LocalFrame;

/**
 * The configuration dialog: every key of {@link ConfigKeys}, grouped in pages, each field checked as it is
 * typed with {@link ExperimentConfig}'s own parsing and {@link ExperimentConfig#validate()} (no rule is repeated
 * here); the reason a value is refused shows beside its field, and Start stays disabled while any is. Loads and
 * saves the JSON configuration; mission files are chosen with a file chooser and previewed on a small map.
 *
 * <p>{@link #showDialog()} blocks (modal) and returns the configuration to run, or empty when cancelled. Event
 * thread only.
 */
public final class ConfigDialog extends JDialog {

    /** A page of the dialog: its title and the keys on it. */
    private record Page(String title, Predicate<ConfigKey> keys) {
    }

    private static final List<Page> PAGES = List.of(
            new Page("UAVs and backend", k -> k.group().equals("uavs") || k.group().equals("home")),
            new Page("Missions", k -> k.group().equals("missions")),
            new Page("Protocol", k -> k.group().equals("protocol")),
            new Page("Radio", k -> k.group().equals("radio")),
            new Page("UAV collisions", k -> k.group().equals("collision")),
            new Page("Wind", k -> k.group().equals("wind")),
            new Page("Performance and rendering", k -> k.group().equals("simulation") || k.group().equals("gui")),
            new Page("Output", k -> k.group().equals("output")));

    private static final Map<String, String> LABELS = Map.ofEntries(
            Map.entry("uavs.count", "Number of UAVs"), Map.entry("uavs.backend", "Flight controllers"),
            Map.entry("uavs.sitlBinary", "SITL binary"), Map.entry("uavs.flightSpeedMps", "Flight speed"),
            Map.entry("uavs.readyTimeoutS", "Wait for ready to arm"),
            Map.entry("uavs.basePort", "TCP port of UAV 0"),
            Map.entry("home.latDeg", "Home latitude"), Map.entry("home.lonDeg", "Home longitude"),
            Map.entry("home.altM", "Home altitude (MSL)"), Map.entry("home.headingDeg", "Heading on the ground"),
            Map.entry("missions.path", "Mission file or folder"), Map.entry("missions.end", "Mission end"),
            Map.entry("missions.rtlAltitudeM", "RTL altitude"),
            Map.entry("missions.minAltitudeM", "Minimum waypoint altitude"),
            Map.entry("missions.altitudeOverrideM", "Altitude override"),
            Map.entry("missions.waypointDelayS", "Waypoint delay"),
            Map.entry("missions.acceptanceRadiusCm", "Waypoint acceptance radius"),
            Map.entry("missions.yawBehavior", "Yaw behaviour"), Map.entry("missions.speedMps", "Mission speed"),
            Map.entry("protocol.name", "Protocol"), Map.entry("protocol.options", "Protocol options"),
            Map.entry("radio.model", "Channel model"), Map.entry("radio.rangeM", "Range (fixed range model)"),
            Map.entry("radio.carrierSensing", "Carrier sensing"),
            Map.entry("radio.collisionDetection", "Collision detection"),
            Map.entry("radio.bufferBytes", "Reception buffer"), Map.entry("radio.dcf", "802.11 DCF back-off"),
            Map.entry("collision.enabled", "Detect UAV collisions"), Map.entry("collision.periodS", "Check period"),
            Map.entry("collision.distanceM", "Horizontal distance"),
            Map.entry("collision.altitudeDifferenceM", "Altitude difference"),
            Map.entry("collision.landAllOnCollision", "Land everyone on a collision"),
            Map.entry("collision.oncePerContact", "Report a contact once"),
            Map.entry("wind.speedMps", "Wind speed"), Map.entry("wind.directionDeg", "Blowing from"),
            Map.entry("simulation.speedup", "Speed-up"), Map.entry("simulation.physicsRateHz", "Physics rate"),
            Map.entry("simulation.clock", "Clock (WALL, or VIRTUAL: as fast as it computes)"),
            Map.entry("simulation.seed", "Random seed"), Map.entry("simulation.timeLimitS", "Time limit"),
            Map.entry("output.folder", "Results folder"), Map.entry("output.pathSampleRateHz", "Path sample rate"),
            Map.entry("output.resources", "Record CPU and memory"),
            Map.entry("gui.renderingQuality", "Map rendering quality"));

    /** Built-in protocol names offered in the protocol combo (any other name may be typed). */
    private static final String[] PROTOCOLS = {"mission", "followme", "mbcap", "loadtest"};

    private final Map<String, KeyField> fields = new LinkedHashMap<>();
    private final Map<String, JLabel> reasons = new LinkedHashMap<>();
    private final JLabel generalProblems = new JLabel(" ");
    private final JButton start = new JButton("Start");
    private final JButton save = new JButton("Save…");
    private final TileSource tileSource;
    private final LatestSnapshot previewSource;
    private final MapView preview;
    private final JLabel previewCaption = new JLabel("No missions chosen.");
    private final WindPreview windPreview = new WindPreview();
    private final JPanel protocolOptionsHolder = new JPanel(new BorderLayout());
    private final Function<String, ProtocolOptionsEditor> optionsEditors;
    private ProtocolOptionsEditor optionsEditor;
    private String optionsEditorProtocol = "";
    private ExperimentConfig base;
    private ExperimentConfig candidate;
    private Map<String, String> problems = Map.of();
    private String missionProblem;
    private String previewedPath = "";
    private long previewVersion;
    private boolean loading;
    private ExperimentConfig result;
    private JFileChooser chooser;

    /** A dialog showing {@code initial}, previews with tiles from {@code tiles}, JSON protocol options. */
    public ConfigDialog(Window owner, ExperimentConfig initial, TileSource tiles) {
        this(owner, initial, tiles, name -> new JsonOptionsEditor());
    }

    /**
     * As above, with the protocols' own option panels: {@code optionsEditors} gives the editor for a protocol
     * name (the protocol SPI's panel, or a {@link JsonOptionsEditor}).
     */
    public ConfigDialog(Window owner, ExperimentConfig initial, TileSource tiles,
            Function<String, ProtocolOptionsEditor> optionsEditors) {
        super(owner, "ArduSim — experiment configuration", ModalityType.APPLICATION_MODAL);
        this.tileSource = Objects.requireNonNull(tiles, "tiles");
        this.optionsEditors = Objects.requireNonNull(optionsEditors, "optionsEditors");
        this.base = Objects.requireNonNull(initial, "initial");
        this.candidate = initial;
        this.previewSource = LatestSnapshot.around(initial.home().point());
        this.preview = new MapView(previewSource, tileSource);
        preview.setPreferredSize(new Dimension(420, 230));
        preview.setMinimumSize(new Dimension(300, 230));
        preview.setName("missions.preview");
        setDefaultCloseOperation(DISPOSE_ON_CLOSE);
        buildUi();
        show(initial);
        pack();
        setMinimumSize(new Dimension(980, 640));
        setLocationRelativeTo(owner);
    }

    // ---- public API ----------------------------------------------------------------------------------------

    /** Shows the dialog (modal) and returns the configuration to run, or empty when cancelled. */
    public Optional<ExperimentConfig> showDialog() {
        result = null;
        setVisible(true);
        return Optional.ofNullable(result);
    }

    /** The configuration as the fields stand (the last that parsed, when some do not). */
    public ExperimentConfig currentConfig() {
        return candidate;
    }

    /** Every problem now shown, by key (a key {@code ""} for those of no single field). */
    public Map<String, String> problems() {
        return problems;
    }

    /** Whether Start is enabled (nothing is invalid). */
    public boolean startEnabled() {
        return start.isEnabled();
    }

    /** The text a key's field shows ({@code true}/{@code false} for check boxes, the constant for choices). */
    public String fieldText(String key) {
        return field(key).text();
    }

    /** Types {@code text} into a key's field (as a user would), revalidating. */
    public void setFieldText(String key, String text) {
        field(key).setText(text);
        revalidateFields();
    }

    /** The reason shown beside a key's field, empty when none. */
    public String reasonShown(String key) {
        JLabel l = reasons.get(key);
        if (l == null || l.getText().isBlank()) {
            return "";
        }
        return unescape(l.getText().replaceAll("<[^>]*>", ""));
    }

    /** Shows every value of {@code config} in the fields. */
    public void show(ExperimentConfig config) {
        base = config;
        loading = true;
        try {
            for (KeyField f : fields.values()) {
                f.show(config);
            }
            ensureOptionsEditor(config.protocol().name());
            optionsEditor.setOptionsJson(config.getText(ConfigKeys.PROTOCOL_OPTIONS.name()));
        } finally {
            loading = false;
        }
        previewedPath = null;
        revalidateFields();
        previewMissions(false);
    }

    /** Reads a JSON configuration into the fields; a bad file is reported in a dialog and nothing changes. */
    public boolean loadFrom(Path file) {
        try {
            show(ExperimentConfig.load(file));
            return true;
        } catch (ConfigException e) {
            ErrorDialogs.show(this, "Cannot load the configuration",
                    file.getFileName() + ": " + String.join("\n", e.problems()));
            return false;
        }
    }

    /** Writes the configuration as the fields stand; a failure is reported in a dialog. */
    public boolean saveTo(Path file) {
        try {
            candidate.save(file);
            return true;
        } catch (IOException | RuntimeException e) {
            ErrorDialogs.show(this, "Cannot save the configuration", file + ": " + e.getMessage());
            return false;
        }
    }

    /**
     * Takes a mission file or folder as if chosen in the file chooser: sets the field and loads it for the
     * preview in the background; a malformed or missing file is reported in a dialog (one line: file, line and
     * what was expected) and listed beside the field.
     */
    public void chooseMissions(Path path) {
        loading = true;
        field(ConfigKeys.MISSIONS_PATH.name()).setText(path.toString());
        loading = false;
        revalidateFields();
        previewMissions(true);
    }

    /** Closes the dialog and stops the preview map's tile loaders. */
    @Override
    public void dispose() {
        preview.dispose();
        super.dispose();
    }

    /** The mission preview map (tests, screenshots). */
    public MapView previewMap() {
        return preview;
    }

    // ---- building ------------------------------------------------------------------------------------------

    private void buildUi() {
        JTabbedPane tabs = new JTabbedPane(JTabbedPane.LEFT);
        tabs.putClientProperty("JTabbedPane.tabAreaAlignment", "leading");
        tabs.putClientProperty("JTabbedPane.tabAlignment", "leading");
        tabs.putClientProperty("JTabbedPane.minimumTabWidth", 190);
        tabs.setName("pages");
        for (Page page : PAGES) {
            tabs.addTab(page.title(), page(page));
        }
        JPanel buttons = new JPanel(new BorderLayout());
        buttons.setBorder(BorderFactory.createEmptyBorder(8, 12, 10, 12));
        JPanel left = new JPanel(new FlowLayout(FlowLayout.LEFT, 6, 0));
        JButton load = new JButton("Load…");
        load.setName("load");
        load.addActionListener(e -> chooseConfigToLoad());
        save.setName("save");
        save.addActionListener(e -> chooseConfigToSave());
        left.add(load);
        left.add(save);
        JPanel right = new JPanel(new FlowLayout(FlowLayout.RIGHT, 6, 0));
        JButton cancel = new JButton("Cancel");
        cancel.setName("cancel");
        cancel.addActionListener(e -> dispose());
        start.setName("start");
        start.addActionListener(e -> {
            if (revalidateFields()) {
                result = candidate;
                dispose();
            }
        });
        right.add(cancel);
        right.add(start);
        getRootPane().setDefaultButton(start);
        generalProblems.setForeground(errorColor());
        generalProblems.setName("problems");
        buttons.add(left, BorderLayout.WEST);
        buttons.add(generalProblems, BorderLayout.CENTER);
        generalProblems.setHorizontalAlignment(SwingConstants.CENTER);
        buttons.add(right, BorderLayout.EAST);
        getContentPane().setLayout(new BorderLayout());
        getContentPane().add(tabs, BorderLayout.CENTER);
        getContentPane().add(buttons, BorderLayout.SOUTH);
    }

    private JComponent page(Page page) {
        JPanel p = new PagePanel();
        p.setBorder(BorderFactory.createEmptyBorder(16, 18, 16, 18));
        int row = 0;
        JLabel title = new JLabel(page.title());
        title.putClientProperty("FlatLaf.styleClass", "h2");
        GridBagConstraints tc = gbc(0, row++);
        tc.gridwidth = 3;
        tc.insets = new Insets(0, 0, 12, 0);
        p.add(title, tc);
        for (ConfigKey k : ConfigKeys.all()) {
            if (!page.keys().test(k)) {
                continue;
            }
            if (k.type() == ConfigKey.Type.JSON_OBJECT) {
                row = addProtocolOptions(p, k, row);
                continue;
            }
            KeyField f = createField(k);
            fields.put(k.name(), f);
            JLabel label = new JLabel(LABELS.getOrDefault(k.name(), k.leaf()));
            label.setLabelFor(f.component());
            label.setToolTipText(k.name());
            GridBagConstraints lc = gbc(0, row);
            lc.anchor = GridBagConstraints.LINE_START;
            p.add(label, lc);
            GridBagConstraints fc = gbc(1, row);
            boolean wide = k.type() == ConfigKey.Type.STRING;
            fc.fill = wide ? GridBagConstraints.HORIZONTAL : GridBagConstraints.NONE;
            fc.weightx = 0;
            JComponent editor = f.component();
            editor.setToolTipText("<html><b>" + k.name() + "</b><br>" + k.doc() + "<br>Allowed: "
                    + (k.type() == ConfigKey.Type.ENUM ? String.join(", ", k.enumConstants()) : allowed(k)) + "</html>");
            if (k.name().equals(ConfigKeys.MISSIONS_PATH.name())) {
                editor = withBrowse(f);
            }
            JPanel cell = new JPanel(new BorderLayout(6, 0));
            cell.add(editor, wide ? BorderLayout.CENTER : BorderLayout.WEST);
            if (!k.unit().isEmpty()) {
                JLabel unit = new JLabel(k.unit());
                unit.putClientProperty("FlatLaf.styleClass", "small");
                cell.add(unit, wide ? BorderLayout.EAST : BorderLayout.CENTER);
            }
            cell.setMinimumSize(cell.getPreferredSize());
            fc.fill = GridBagConstraints.HORIZONTAL;
            p.add(cell, fc);
            JLabel reason = new JLabel(" ");
            reason.setName(k.name() + ".reason");
            reason.setForeground(errorColor());
            reasons.put(k.name(), reason);
            GridBagConstraints rc = gbc(2, row);
            rc.weightx = 1;
            rc.fill = GridBagConstraints.HORIZONTAL;
            rc.insets = new Insets(2, 10, 0, 4);
            p.add(reason, rc);
            row++;
            JLabel doc = new JLabel("<html><div style='width:290px'>" + escape(k.doc()) + "</div></html>");
            doc.putClientProperty("FlatLaf.styleClass", "small");
            doc.setForeground(UIManager.getColor("Label.disabledForeground"));
            GridBagConstraints dc = gbc(1, row++);
            dc.insets = new Insets(0, 4, 8, 4);
            p.add(doc, dc);
            if (k.name().equals(ConfigKeys.MISSIONS_PATH.name())) {
                GridBagConstraints pc = gbc(1, row++);
                pc.gridwidth = 2;
                pc.fill = GridBagConstraints.HORIZONTAL;
                pc.insets = new Insets(0, 4, 12, 4);
                JPanel box = new JPanel(new BorderLayout(0, 4));
                box.add(previewCaption, BorderLayout.NORTH);
                previewCaption.setName("missions.caption");
                box.add(preview, BorderLayout.CENTER);
                p.add(box, pc);
            }
        }
        if (page.title().equals("Wind")) {
            GridBagConstraints pc = gbc(1, row++);
            pc.anchor = GridBagConstraints.LINE_START;
            pc.insets = new Insets(8, 4, 0, 4);
            p.add(windPreview, pc);
        }
        GridBagConstraints filler = gbc(0, row);
        filler.weighty = 1;
        p.add(Box.createVerticalGlue(), filler);
        JScrollPane scroll = new JScrollPane(p);
        scroll.setBorder(BorderFactory.createEmptyBorder());
        scroll.getVerticalScrollBar().setUnitIncrement(16);
        return scroll;
    }

    private int addProtocolOptions(JPanel p, ConfigKey k, int row) {
        GridBagConstraints lc = gbc(0, row);
        lc.anchor = GridBagConstraints.FIRST_LINE_START;
        p.add(new JLabel(LABELS.get(k.name())), lc);
        GridBagConstraints oc = gbc(1, row);
        oc.fill = GridBagConstraints.BOTH;
        p.add(protocolOptionsHolder, oc);
        JLabel reason = new JLabel(" ");
        reason.setName(k.name() + ".reason");
        reason.setForeground(errorColor());
        reasons.put(k.name(), reason);
        GridBagConstraints rc = gbc(2, row);
        rc.weightx = 1;
        rc.insets = new Insets(2, 10, 0, 4);
        rc.anchor = GridBagConstraints.FIRST_LINE_START;
        p.add(reason, rc);
        return row + 1;
    }

    private JComponent withBrowse(KeyField f) {
        JPanel p = new JPanel(new BorderLayout(4, 0));
        p.add(f.component(), BorderLayout.CENTER);
        JButton browse = new JButton("Browse…");
        browse.setName("missions.browse");
        browse.addActionListener(e -> {
            JFileChooser c = chooser();
            c.setFileSelectionMode(JFileChooser.FILES_AND_DIRECTORIES);
            c.resetChoosableFileFilters();
            c.setFileFilter(new FileNameExtensionFilter("Missions (.waypoints, .kml)", "waypoints", "kml"));
            if (c.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
                chooseMissions(c.getSelectedFile().toPath());
            }
        });
        p.add(browse, BorderLayout.EAST);
        return p;
    }

    private KeyField createField(ConfigKey k) {
        KeyField f = switch (k.type()) {
            case BOOLEAN -> new CheckField(k);
            case ENUM -> new ChoiceField(k, k.enumConstants().toArray(String[]::new), false);
            case STRING -> k.name().equals(ConfigKeys.PROTOCOL_NAME.name()) ? new ChoiceField(k, PROTOCOLS, true)
                    : new TextField(k, 15);
            default -> new TextField(k, 10);
        };
        f.component().setName(k.name());
        if (k.name().equals(ConfigKeys.MISSIONS_PATH.name()) && f.component() instanceof JTextField t) {
            // a typed path is previewed when the user presses Enter or leaves the field
            t.addActionListener(e -> previewIfChanged());
            t.addFocusListener(new java.awt.event.FocusAdapter() {
                @Override
                public void focusLost(java.awt.event.FocusEvent e) {
                    previewIfChanged();
                }
            });
        }
        f.onChange(() -> {
            if (!loading) {
                revalidateFields();
            }
        });
        return f;
    }

    // ---- validation ----------------------------------------------------------------------------------------

    /** Rebuilds the candidate configuration from the fields, shows every reason; true when all is valid. */
    private boolean revalidateFields() {
        Map<String, String> found = new LinkedHashMap<>();
        ExperimentConfig c = base;
        for (KeyField f : fields.values()) {
            if (f.text().equals(f.shownText(base))) {
                continue; // unchanged: keeps whether the key was given (the runner reads that, e.g. uavs.count)
            }
            try {
                c = c.with(f.key().name(), f.text());
            } catch (ConfigException e) {
                found.put(f.key().name(), e.problems().get(0));
            }
        }
        if (optionsEditor != null && !sameJson(optionsEditor.optionsJson(), base.protocolOptions())) {
            try {
                c = c.with(ConfigKeys.PROTOCOL_OPTIONS.name(), optionsEditor.optionsJson());
            } catch (ConfigException e) {
                found.put(ConfigKeys.PROTOCOL_OPTIONS.name(), "protocol.options must be a JSON object");
            }
        }
        for (String problem : ExperimentChecks.problems(c)) {
            String key = keyOf(problem);
            found.putIfAbsent(key, problem);
        }
        if (missionProblem != null && Objects.equals(previewedPath, c.missions().path())) {
            found.putIfAbsent(ConfigKeys.MISSIONS_PATH.name(), missionProblem);
        }
        candidate = c;
        problems = Map.copyOf(found);
        for (var e : reasons.entrySet()) {
            String reason = found.get(e.getKey());
            e.getValue().setText(reason == null ? " " : "<html><div style='width:200px'>"
                    + escape(shorten(reason, e.getKey())) + "</div></html>");
            e.getValue().setToolTipText(reason == null ? null
                    : "<html>" + escape(reason).replace("\n", "<br>") + "</html>");
        }
        String general = found.get("");
        generalProblems.setText(general == null ? " " : general);
        boolean ok = found.isEmpty();
        start.setEnabled(ok);
        save.setEnabled(ok);
        if (!loading) {
            ensureOptionsEditor(c.protocol().name());
            windPreview.setWind(c.wind().speedMps(), c.wind().directionDeg());
            preview.setRenderingQuality(c.gui().renderingQuality());
        }
        return ok;
    }

    /** The key a validation message is about: the longest key name it starts with, or "" for none. */
    private static String keyOf(String problem) {
        String best = "";
        for (ConfigKey k : ConfigKeys.all()) {
            String n = k.name();
            if (problem.startsWith(n) && n.length() > best.length()
                    && (problem.length() == n.length() || !Character.isLetterOrDigit(problem.charAt(n.length())))) {
                best = n;
            }
        }
        return best;
    }

    /** The first line of the message, without the key name it starts with (the field's label says which key). */
    private static String shorten(String reason, String key) {
        String r = reason.startsWith(key) ? reason.substring(key.length()).replaceFirst("^[:\\s]+", "") : reason;
        r = r.lines().findFirst().orElse(r);   // the tooltip has the rest (e.g. where to get the SITL binary)
        return r.isEmpty() ? reason : Character.toUpperCase(r.charAt(0)) + r.substring(1);
    }

    private void ensureOptionsEditor(String protocol) {
        if (optionsEditor != null && optionsEditorProtocol.equals(protocol)) {
            return;
        }
        String keep = optionsEditor != null ? optionsEditor.optionsJson() : "{}";
        optionsEditor = optionsEditors.apply(protocol);
        optionsEditorProtocol = protocol;
        optionsEditor.setOptionsJson(keep);
        optionsEditor.onChange(() -> {
            if (!loading) {
                revalidateFields();
            }
        });
        protocolOptionsHolder.removeAll();
        protocolOptionsHolder.add(optionsEditor.component(), BorderLayout.CENTER);
        protocolOptionsHolder.revalidate();
        protocolOptionsHolder.repaint();
    }

    // ---- missions preview ----------------------------------------------------------------------------------

    private void previewIfChanged() {
        if (!Objects.equals(previewedPath, candidate.missions().path())) {
            previewMissions(false);
        }
    }

    private void previewMissions(boolean reportInDialog) {
        String text = candidate.missions().path();
        if (text.isBlank()) {
            missionProblem = null;
            previewedPath = text;
            previewCaption.setText("No missions chosen.");
            publishPreview(List.of());
            return;
        }
        Path path;
        try {
            path = Path.of(text);
        } catch (java.nio.file.InvalidPathException e) {
            return; // validate() already says so beside the field
        }
        var frame = new LocalFrame(candidate.home().point());
        previewCaption.setText("Loading " + path.getFileName() + "…");
        new SwingWorker<List<PlannedPath>, Void>() {
            @Override
            protected List<PlannedPath> doInBackground() throws Exception {
                List<Mission> missions = MissionFiles.load(path);
                return PlannedPath.of(missions, frame);
            }

            @Override
            protected void done() {
                if (!text.equals(candidate.missions().path())) {
                    return; // the field changed meanwhile
                }
                previewedPath = text;
                try {
                    List<PlannedPath> planned = get();
                    missionProblem = null;
                    previewCaption.setText(planned.size() + (planned.size() == 1 ? " mission" : " missions")
                            + " in " + path.getFileName() + " (dashed: planned paths)");
                    publishPreview(planned);
                } catch (ExecutionException e) {
                    missionProblem = missionReason(path, e.getCause());
                    previewCaption.setText("Cannot preview: " + missionProblem);
                    publishPreview(List.of());
                    if (reportInDialog) {
                        ErrorDialogs.show(ConfigDialog.this, "Cannot read the missions", missionProblem);
                    }
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
                revalidateFields();
            }
        }.execute();
    }

    private static String missionReason(Path path, Throwable cause) {
        if (cause instanceof MissionFormatException m) {
            return m.getMessage();
        }
        if (cause instanceof NoSuchFileException) {
            return path + ": no such file or folder";
        }
        if (cause instanceof IOException io) {
            return path + ": " + (io.getMessage() != null ? io.getMessage() : io.getClass().getSimpleName());
        }
        return path + ": " + cause;
    }

    private void publishPreview(List<PlannedPath> planned) {
        previewSource.publish(MapSnapshot.ofPlanned(++previewVersion, candidate.home().point(), planned));
        preview.pull();
        preview.fitAll();
    }

    // ---- files ---------------------------------------------------------------------------------------------

    private JFileChooser chooser() {
        if (chooser == null) {
            chooser = new JFileChooser(Path.of("").toAbsolutePath().toFile());
        }
        return chooser;
    }

    private void chooseConfigToLoad() {
        JFileChooser c = chooser();
        c.setFileSelectionMode(JFileChooser.FILES_ONLY);
        c.resetChoosableFileFilters();
        c.setFileFilter(new FileNameExtensionFilter("ArduSim configuration (.json)", "json"));
        if (c.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
            loadFrom(c.getSelectedFile().toPath());
        }
    }

    private void chooseConfigToSave() {
        JFileChooser c = chooser();
        c.setFileSelectionMode(JFileChooser.FILES_ONLY);
        c.resetChoosableFileFilters();
        c.setFileFilter(new FileNameExtensionFilter("ArduSim configuration (.json)", "json"));
        if (c.showSaveDialog(this) == JFileChooser.APPROVE_OPTION) {
            Path p = c.getSelectedFile().toPath();
            if (!p.getFileName().toString().contains(".")) {
                p = p.resolveSibling(p.getFileName() + ".json");
            }
            if (Files.exists(p) && javax.swing.JOptionPane.showConfirmDialog(this, p.getFileName()
                    + " exists. Replace it?", "Save configuration", javax.swing.JOptionPane.YES_NO_OPTION)
                    != javax.swing.JOptionPane.YES_OPTION) {
                return;
            }
            saveTo(p);
        }
    }

    // ---- helpers -------------------------------------------------------------------------------------------

    private KeyField field(String key) {
        KeyField f = fields.get(key);
        if (f == null) {
            throw new IllegalArgumentException("no field for " + key);
        }
        return f;
    }

    private static boolean sameJson(String text, com.google.gson.JsonObject value) {
        try {
            return com.google.gson.JsonParser.parseString(text).equals(value);
        } catch (com.google.gson.JsonParseException e) {
            return false;
        }
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }

    private static String unescape(String s) {
        return s.replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&");
    }

    /** A page that follows the dialog's width (wrapping its texts) and scrolls only vertically. */
    private static final class PagePanel extends JPanel implements javax.swing.Scrollable {
        PagePanel() {
            super(new GridBagLayout());
        }

        @Override
        public Dimension getPreferredScrollableViewportSize() {
            return getPreferredSize();
        }

        @Override
        public int getScrollableUnitIncrement(java.awt.Rectangle visible, int orientation, int direction) {
            return 16;
        }

        @Override
        public int getScrollableBlockIncrement(java.awt.Rectangle visible, int orientation, int direction) {
            return visible.height - 32;
        }

        @Override
        public boolean getScrollableTracksViewportWidth() {
            return true;
        }

        @Override
        public boolean getScrollableTracksViewportHeight() {
            return getParent() != null && getParent().getHeight() > getPreferredSize().height;
        }
    }

    private static String allowed(ConfigKey k) {
        String r = k.rangeText();
        return r.isBlank() ? "any" : r;
    }

    private static Color errorColor() {
        Color c = UIManager.getColor("Component.error.focusedBorderColor");
        return c != null ? c : new Color(0xD32F2F);
    }

    private static GridBagConstraints gbc(int x, int y) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridx = x;
        c.gridy = y;
        c.insets = new Insets(2, 4, 0, 4);
        c.anchor = GridBagConstraints.LINE_START;
        return c;
    }

    // ---- fields --------------------------------------------------------------------------------------------

    /** The editor of one key. */
    private abstract static class KeyField {
        private final ConfigKey key;

        KeyField(ConfigKey key) {
            this.key = key;
        }

        ConfigKey key() {
            return key;
        }

        abstract JComponent component();

        abstract String text();

        abstract void setText(String text);

        abstract void onChange(Runnable r);

        void show(ExperimentConfig c) {
            setText(shownText(c));
        }

        /** The text this field shows for a configuration's value. */
        String shownText(ExperimentConfig c) {
            Object v = c.get(key.name());
            return v == null ? "" : c.getText(key.name());
        }
    }

    private static final class TextField extends KeyField {
        private final JTextField text;

        TextField(ConfigKey key, int columns) {
            super(key);
            text = new JTextField(columns);
            if (key.type() == ConfigKey.Type.OPTIONAL_DOUBLE) {
                text.putClientProperty("JTextField.placeholderText", "none");
            }
        }

        @Override
        JComponent component() {
            return text;
        }

        @Override
        String text() {
            return text.getText();
        }

        @Override
        void setText(String t) {
            text.setText(t);
        }

        @Override
        void onChange(Runnable r) {
            text.getDocument().addDocumentListener(new DocumentListener() {
                @Override
                public void insertUpdate(DocumentEvent e) {
                    r.run();
                }

                @Override
                public void removeUpdate(DocumentEvent e) {
                    r.run();
                }

                @Override
                public void changedUpdate(DocumentEvent e) {
                    r.run();
                }
            });
        }
    }

    private static final class CheckField extends KeyField {
        private final JCheckBox box = new JCheckBox();

        CheckField(ConfigKey key) {
            super(key);
        }

        @Override
        JComponent component() {
            return box;
        }

        @Override
        String text() {
            return Boolean.toString(box.isSelected());
        }

        @Override
        void setText(String t) {
            box.setSelected(Boolean.parseBoolean(t.trim()));
        }

        @Override
        void onChange(Runnable r) {
            box.addItemListener(e -> r.run());
        }
    }

    private static final class ChoiceField extends KeyField {
        private final JComboBox<String> combo;

        ChoiceField(ConfigKey key, String[] choices, boolean editable) {
            super(key);
            combo = new JComboBox<>(choices);
            combo.setEditable(editable);
        }

        @Override
        JComponent component() {
            return combo;
        }

        @Override
        String text() {
            if (combo.isEditable()) {
                Component editor = combo.getEditor().getEditorComponent();
                if (editor instanceof JTextField t) {
                    return t.getText();
                }
            }
            Object v = combo.getSelectedItem();
            return v == null ? "" : v.toString();
        }

        @Override
        void setText(String t) {
            combo.setSelectedItem(t);
            if (combo.isEditable() && combo.getEditor().getEditorComponent() instanceof JTextField f) {
                f.setText(t);
            }
        }

        @Override
        void onChange(Runnable r) {
            combo.addActionListener(e -> r.run());
            if (combo.isEditable() && combo.getEditor().getEditorComponent() instanceof JTextField f) {
                f.getDocument().addDocumentListener(new DocumentListener() {
                    @Override
                    public void insertUpdate(DocumentEvent e) {
                        r.run();
                    }

                    @Override
                    public void removeUpdate(DocumentEvent e) {
                        r.run();
                    }

                    @Override
                    public void changedUpdate(DocumentEvent e) {
                        r.run();
                    }
                });
            }
        }
    }

    /** Every key with a field or editor in this dialog (tests check that none is missing). */
    List<String> keysShown() {
        List<String> keys = new ArrayList<>(fields.keySet());
        keys.add(ConfigKeys.PROTOCOL_OPTIONS.name());
        return keys;
    }

    /** The protocol options editor now shown. */
    ProtocolOptionsEditor optionsEditor() {
        return optionsEditor;
    }
}
