package org.ardusim.experiment.config;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.ardusim.mission.MissionEnd;
import org.ardusim.mission.MissionOptions;
import org.ardusim.mission.YawBehavior;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ExperimentConfigTest {
    @TempDir
    Path dir;

    private Path write(String name, String content) throws IOException {
        Path f = dir.resolve(name);
        Files.writeString(f, content, StandardCharsets.UTF_8);
        return f;
    }

    @Test
    void defaultsMatchTheDesign() {
        ExperimentConfig c = ExperimentConfig.defaults();
        assertThat(c.uavs()).isEqualTo(new ExperimentConfig.Uavs(1, Backend.EMBEDDED, "", 10, 120, 5760));
        assertThat(c.home()).isEqualTo(new ExperimentConfig.Home(39.482, -0.346, 0, 0));
        assertThat(c.radio()).isEqualTo(new ExperimentConfig.Radio(RadioModel.UNRESTRICTED, 800, true, true, 163840,
                false));
        assertThat(c.collision()).isEqualTo(new ExperimentConfig.Collision(true, 0.5, 5, 20, false, true));
        assertThat(c.simulation()).isEqualTo(new ExperimentConfig.Simulation(1, 100, 1, 0, ClockChoice.WALL, true));
        assertThat(c.output().folder()).isEqualTo("results");
        assertThat(c.protocol().name()).isEqualTo("mission");
        assertThat(c.protocol().options().size()).isZero();
        assertThat(c.missionOptions()).isEqualTo(MissionOptions.defaults());
        assertThat(c.validate()).isEmpty();
    }

    @Test
    void anEmptyObjectIsTheDefaults() throws ConfigException {
        assertThat(ExperimentConfig.parse("empty.json", "{}")).isEqualTo(ExperimentConfig.defaults());
    }

    @Test
    void missingKeysTakeTheirDefaultAndGivenOnesAreExplicit() throws Exception {
        Path f = write("c.json",
                "{\"uavs\": {\"count\": 12}, \"radio\": {\"model\": \"fixed-range\", \"rangeM\": 300}}");
        ExperimentConfig c = ExperimentConfig.load(f);
        assertThat(c.uavs().count()).isEqualTo(12);
        assertThat(c.uavs().backend()).isEqualTo(Backend.EMBEDDED);
        assertThat(c.radio().model()).isEqualTo(RadioModel.FIXED_RANGE);
        assertThat(c.radio().rangeM()).isEqualTo(300);
        assertThat(c.radio().bufferBytes()).isEqualTo(163840);
        assertThat(c.isExplicit("uavs.count")).isTrue();
        assertThat(c.isExplicit("uavs.backend")).isFalse();
    }

    @Test
    void aSavedFileLoadsBackEqual() throws Exception {
        JsonObject options = JsonParser.parseString("{\"rate\": 5, \"nested\": {\"a\": [1, 2]}}").getAsJsonObject();
        ExperimentConfig c = ExperimentConfig.defaults()
                .with("uavs.count", "250").with("uavs.backend", "sitl").with("uavs.sitlBinary", "/opt/ardu copter")
                .with("home.latDeg", "40.1234567").with("missions.altitudeOverrideM", "42.5")
                .with("missions.end", "RTL").with("missions.yawBehavior", "NEVER_CHANGE")
                .with("radio.carrierSensing", "off").with("simulation.seed", "-9007199254740")
                .with("wind.directionDeg", "359.9").withValue("protocol.options", options)
                .with("gui.renderingQuality", "rq1");
        Path f = dir.resolve("saved.json");
        c.save(f);
        ExperimentConfig back = ExperimentConfig.load(f);
        assertThat(back).isEqualTo(c);
        assertThat(back.toJson()).isEqualTo(c.toJson());
        assertThat(back.uavs().sitlBinary()).isEqualTo("/opt/ardu copter");
        assertThat(back.simulation().seed()).isEqualTo(-9007199254740L);
        assertThat(back.protocol().options()).isEqualTo(options);
        assertThat(back.missions().altitudeOverrideM()).hasValue(42.5);
        assertThat(back.missionOptions().end()).isEqualTo(MissionEnd.RTL);
        assertThat(dir.toFile().list()).containsExactly("saved.json");
    }

    @Test
    void theSavedFileHoldsEveryKeyWithNullForNone() throws Exception {
        JsonObject root = JsonParser.parseString(ExperimentConfig.defaults().toJson()).getAsJsonObject();
        for (ConfigKey k : ConfigKeys.all()) {
            assertThat(root.getAsJsonObject(k.group()).has(k.leaf())).as(k.name()).isTrue();
        }
        assertThat(root.getAsJsonObject("missions").get("speedMps").isJsonNull()).isTrue();
    }

    @Test
    void anUnknownKeyIsRefusedWithTheClosestKnownKey() throws IOException {
        Path f = write("typo.json", "{\"radio\": {\"rnageM\": 500}}");
        assertThatThrownBy(() -> ExperimentConfig.load(f))
                .isInstanceOf(ConfigException.class)
                .hasMessage(f + ": unknown key 'radio.rnageM' — did you mean 'radio.rangeM'?");
    }

    @Test
    void keysMayBeGivenByTheirDottedNameAtTheTopAsInABatchsVary() throws ConfigException {
        ExperimentConfig dotted = ExperimentConfig.parse("c.json",
                "{\"radio.model\": \"FIXED_RANGE\", \"uavs\": {\"count\": 7}, \"simulation.clock\": \"VIRTUAL\"}");
        ExperimentConfig nested = ExperimentConfig.parse("c.json",
                "{\"radio\": {\"model\": \"FIXED_RANGE\"}, \"uavs\": {\"count\": 7}, "
                        + "\"simulation\": {\"clock\": \"VIRTUAL\"}}");
        assertThat(dotted).isEqualTo(nested);
        assertThat(dotted.uavs().count()).isEqualTo(7);
        assertThat(dotted.simulation().virtual()).isTrue();
        assertThatThrownBy(() -> ExperimentConfig.parse("c.json", "{\"radio.rnageM\": 5}"))
                .hasMessage("c.json: unknown key 'radio.rnageM' — did you mean 'radio.rangeM'?");
        assertThatThrownBy(() -> ExperimentConfig.parse("c.json", "{\"uavs.count\": 3, \"uavs\": {\"count\": 4}}"))
                .hasMessage("c.json: uavs.count is given twice (once as \"uavs.count\" and once inside \"uavs\"); "
                        + "keep one");
        assertThatThrownBy(() -> ExperimentConfig.parse("c.json", "{\"uavs.count\": \"ten\"}"))
                .hasMessage("c.json: uavs.count must be an integer, got \"ten\"");
    }

    @Test
    void aMisspeltGroupStillGetsSuggestionsForItsKeys() {
        assertThatThrownBy(() -> ExperimentConfig.parse("c.json", "{\"raido\": {\"model\": \"WIFI_80211A\"}}"))
                .hasMessage("c.json: unknown key 'raido.model' — did you mean 'radio.model'?");
    }

    @Test
    void aKeyFarFromAnyOtherGetsNoSuggestion() {
        assertThatThrownBy(() -> ExperimentConfig.parse("c.json", "{\"wind\": {\"turbulenceIntensity\": 1}}"))
                .hasMessage("c.json: unknown key 'wind.turbulenceIntensity' (see docs/config.md for every key)");
    }

    @Test
    void everyProblemOfAFileIsReportedOneLineEach() {
        String json = "{\"uavs\": {\"count\": \"ten\", \"backend\": \"qemu\"}, \"radio\": {\"carrierSensing\": 1},"
                + " \"collison\": {\"periodS\": 1}, \"home\": 5}";
        assertThatThrownBy(() -> ExperimentConfig.parse("c.json", json))
                .isInstanceOfSatisfying(ConfigException.class, e -> assertThat(e.problems()).containsExactly(
                        "c.json: uavs.count must be an integer, got \"ten\"",
                        "c.json: uavs.backend must be one of EMBEDDED, SITL, got 'qemu'",
                        "c.json: radio.carrierSensing must be true or false, got 1",
                        "c.json: unknown key 'collison.periodS' — did you mean 'collision.periodS'?",
                        "c.json: home must be an object { ... } of keys latDeg, lonDeg, altM, headingDeg, got 5"));
    }

    @Test
    void aSeedKeepsEverySixtyFourBits() throws ConfigException {
        ExperimentConfig c = ExperimentConfig.parse("c.json", "{\"simulation\": {\"seed\": 9223372036854775807}}");
        assertThat(c.simulation().seed()).isEqualTo(Long.MAX_VALUE);
        assertThat(c.with("simulation.seed", "-9223372036854775808").simulation().seed()).isEqualTo(Long.MIN_VALUE);
        assertThatThrownBy(() -> c.with("simulation.seed", "9223372036854775808"))
                .hasMessage("simulation.seed must be a whole number, got '9223372036854775808'");
    }

    @Test
    void aFractionalCountIsNotAnInteger() {
        assertThatThrownBy(() -> ExperimentConfig.parse("c.json", "{\"uavs\": {\"count\": 2.5}}"))
                .hasMessage("c.json: uavs.count must be an integer, got 2.5");
    }

    @Test
    void malformedJsonNamesTheFileAndPosition() throws IOException {
        Path f = write("bad.json", "{\n  \"uavs\": {\"count\": 3,}\n}\n");
        assertThatThrownBy(() -> ExperimentConfig.load(f))
                .isInstanceOf(ConfigException.class)
                .hasMessageStartingWith(f + ": malformed JSON: ")
                .hasMessageContaining("line 2")
                .satisfies(e -> assertThat(e.getMessage()).doesNotContain("\n"));
    }

    @Test
    void commentsAndAnEmptyFileGetAPlainExplanation() {
        assertThatThrownBy(() -> ExperimentConfig.parse("c.json", "{ // my settings\n}"))
                .hasMessage("c.json: malformed JSON: line 1 column 4: not standard JSON (no comments, single quotes,"
                        + " unquoted names or text after the end)");
        assertThatThrownBy(() -> ExperimentConfig.parse("c.json", "{\n  \"uavs\": {\"count\": 3,}\n}\n"))
                .hasMessage("c.json: malformed JSON: line 2 column 24: expected a quoted key (a comma too many?)");
        assertThatThrownBy(() -> ExperimentConfig.parse("c.json", "  "))
                .hasMessage("c.json: empty file; a configuration is a JSON object, {} for every default");
    }

    @Test
    void aTopLevelArrayIsNotAConfiguration() {
        assertThatThrownBy(() -> ExperimentConfig.parse("c.json", "[1, 2]"))
                .hasMessage("c.json: a configuration is a JSON object { ... }, got [1,2]");
    }

    @Test
    void aMissingFileIsOneLine() {
        Path f = dir.resolve("nope.json");
        assertThatThrownBy(() -> ExperimentConfig.load(f)).hasMessage(f + ": no such configuration file");
    }

    @Test
    void validateNamesEveryBadValueAndItsRange() {
        ExperimentConfig c = ExperimentConfig.defaults();
        c = with(c, "uavs.count", "0");
        c = with(c, "radio.rangeM", "-3");
        c = with(c, "home.latDeg", "91");
        c = with(c, "home.headingDeg", "360");
        c = with(c, "collision.periodS", "0");
        c = with(c, "missions.speedMps", "-1");
        assertThat(c.validate()).containsExactly(
                "uavs.count must be 1..5000, got 0",
                "home.latDeg must be -90..90 deg, got 91",
                "home.headingDeg must be ≥ 0 and < 360 deg, got 360",
                "missions.speedMps must be 0..50 m/s, got -1",
                "radio.rangeM must be > 0 and ≤ 100000 m, got -3",
                "collision.periodS must be > 0 and ≤ 60 s, got 0");
    }

    @Test
    void validateLeavesTheSitlBinaryToItsLookupOrder() {
        // a blank uavs.sitlBinary may still be found through ARDUSIM_SITL or sitl/arducopter (ExperimentChecks)
        ExperimentConfig c = with(ExperimentConfig.defaults(), "uavs.backend", "SITL");
        assertThat(c.validate()).isEmpty();
    }

    @Test
    void validateChecksThatTheMissionsPathExists() throws IOException {
        Path missing = dir.resolve("missing.waypoints");
        assertThat(with(ExperimentConfig.defaults(), "missions.path", missing.toString()).validate())
                .containsExactly("missions.path: no such file or folder: " + missing);
        Path present = write("m.waypoints", "QGC WPL 110\n");
        assertThat(with(ExperimentConfig.defaults(), "missions.path", present.toString()).validate()).isEmpty();
    }

    @Test
    void settingByDottedKeyChecksTheType() {
        ExperimentConfig c = ExperimentConfig.defaults();
        assertThatThrownBy(() -> c.with("radio.rangeM", "far")).isInstanceOf(ConfigException.class)
                .hasMessage("radio.rangeM must be a number (m), got 'far'");
        assertThatThrownBy(() -> c.with("radio.model", "LORA"))
                .hasMessage("radio.model must be one of UNRESTRICTED, FIXED_RANGE, WIFI_80211A, got 'LORA'");
        assertThatThrownBy(() -> c.with("collision.enabled", "maybe"))
                .hasMessage("collision.enabled must be true or false, got 'maybe'");
        assertThatThrownBy(() -> c.with("radio.rnageM", "5"))
                .hasMessage("unknown key 'radio.rnageM' — did you mean 'radio.rangeM'?");
        assertThatThrownBy(() -> c.withValue("uavs.count", "12"))
                .hasMessage("uavs.count must be an integer, got 12");
    }

    @Test
    void severalSettingsAreAppliedInOrderAndAllTheirProblemsReported() throws ConfigException {
        java.util.Map<String, String> ok = new java.util.LinkedHashMap<>();
        ok.put("uavs.count", "10");
        ok.put("radio.model", "WIFI_80211A");
        ok.put("uavs.count", "20");
        ExperimentConfig c = ExperimentConfig.defaults().withAll(ok);
        assertThat(c.uavs().count()).isEqualTo(20);
        assertThat(c.radio().model()).isEqualTo(RadioModel.WIFI_80211A);
        java.util.Map<String, String> bad = new java.util.LinkedHashMap<>();
        bad.put("uavs.count", "many");
        bad.put("radio.model", "FIXED_RANGE");
        bad.put("wind.sped", "3");
        assertThatThrownBy(() -> ExperimentConfig.defaults().withAll(bad))
                .isInstanceOfSatisfying(ConfigException.class, e -> assertThat(e.problems()).containsExactly(
                        "uavs.count must be an integer, got 'many'",
                        "unknown key 'wind.sped' — did you mean 'wind.speedMps'?"));
    }

    @Test
    void settingLeavesTheOriginalUnchanged() throws ConfigException {
        ExperimentConfig c = ExperimentConfig.defaults();
        ExperimentConfig d = c.with("radio.model", "FIXED_RANGE");
        assertThat(c.radio().model()).isEqualTo(RadioModel.UNRESTRICTED);
        assertThat(d.radio().model()).isEqualTo(RadioModel.FIXED_RANGE);
        assertThat(d).isNotEqualTo(c);
        assertThat(d.toString()).isEqualTo("ExperimentConfig[radio.model=FIXED_RANGE]");
    }

    @Test
    void optionalNumbersAcceptNoneAndTextRoundTrips() throws ConfigException {
        ExperimentConfig c = ExperimentConfig.defaults().with("missions.speedMps", "7.5");
        assertThat(c.missions().speedMps()).hasValue(7.5);
        assertThat(c.getText("missions.speedMps")).isEqualTo("7.5");
        ExperimentConfig none = c.with("missions.speedMps", "none");
        assertThat(none.missions().speedMps()).isEmpty();
        assertThat(none.getText("missions.speedMps")).isEqualTo("none");
        for (ConfigKey k : ConfigKeys.all()) {
            ExperimentConfig d = ExperimentConfig.defaults();
            assertThat(d.with(k.name(), d.getText(k.name()))).as(k.name()).isEqualTo(d);
        }
    }

    @Test
    void protocolOptionsCanBeSetMemberByMember() throws ConfigException {
        ExperimentConfig c = ExperimentConfig.defaults()
                .with("protocol.options.packetsPerSecond", "5")
                .with("protocol.options.formation.shape", "circle")
                .with("protocol.options.verbose", "true");
        JsonObject o = c.protocol().options();
        assertThat(o.get("packetsPerSecond").getAsInt()).isEqualTo(5);
        assertThat(o.get("packetsPerSecond").getAsJsonPrimitive().isNumber()).isTrue();
        assertThat(o.getAsJsonObject("formation").get("shape").getAsString()).isEqualTo("circle");
        assertThat(o.get("verbose").getAsBoolean()).isTrue();
        o.addProperty("packetsPerSecond", 99);
        assertThat(c.protocol().options().get("packetsPerSecond").getAsInt()).as("a copy").isEqualTo(5);
    }

    @Test
    void protocolOptionsAreNotCheckedForUnknownKeys() throws ConfigException {
        ExperimentConfig c = ExperimentConfig.parse("c.json",
                "{\"protocol\": {\"name\": \"loadtest\", \"options\": {\"whatever\": {\"x\": 1}}}}");
        assertThat(c.protocol().name()).isEqualTo("loadtest");
        assertThat(c.protocol().options().getAsJsonObject("whatever").get("x").getAsInt()).isEqualTo(1);
    }

    @Test
    void missionOptionsMirrorTheMissionsGroup() throws ConfigException {
        MissionOptions o = ExperimentConfig.defaults().with("missions.end", "land")
                .with("missions.minAltitudeM", "8").with("missions.waypointDelayS", "2")
                .with("missions.acceptanceRadiusCm", "150").with("missions.yawBehavior", "face-along-gps-course")
                .with("missions.speedMps", "4").with("missions.rtlAltitudeM", "30").missionOptions();
        assertThat(o).isEqualTo(MissionOptions.defaults().withEnd(MissionEnd.LAND).withMinAltitudeM(8)
                .withWaypointDelayS(2).withAcceptanceRadiusCm(150).withYawBehavior(YawBehavior.FACE_ALONG_GPS_COURSE)
                .withSpeedMps(4).withRtlAltitudeM(30));
    }

    @Test
    void suggestionsToleratesSwappedLettersAndCase() {
        assertThat(ConfigKeys.suggestion("uavs.cuont")).hasValue("uavs.count");
        assertThat(ConfigKeys.suggestion("RADIO.MODEL")).hasValue("radio.model");
        assertThat(ConfigKeys.suggestion("completely.different")).isEmpty();
        assertThat(ConfigKeys.suggestion("radio.range")).as("the unit left out").hasValue("radio.rangeM");
        assertThat(ConfigKeys.suggestion("collision.priod")).hasValue("collision.periodS");
        assertThat(ConfigKeys.suggestion("seed")).as("a key without its group").hasValue("simulation.seed");
        assertThat(ConfigKeys.suggestion("uavs.speedup")).as("a key in the wrong group")
                .hasValue("simulation.speedup");
    }

    @Test
    void keysAreUniqueAndGrouped() {
        List<String> names = ConfigKeys.all().stream().map(ConfigKey::name).toList();
        assertThat(names).doesNotHaveDuplicates();
        assertThat(ConfigKeys.groups()).containsExactly("uavs", "home", "missions", "protocol", "radio",
                "collision", "wind", "simulation", "output", "gui");
    }

    private static ExperimentConfig with(ExperimentConfig c, String key, String value) {
        try {
            return c.with(key, value);
        } catch (ConfigException e) {
            throw new AssertionError(e.getMessage());
        }
    }
}
