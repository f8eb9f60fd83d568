package org.ardusim.experiment.config;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/**
 * docs/config.md is generated from ConfigKeys. When this test fails, regenerate:
 * {@code mvn -q -o test -Dtest=ConfigDocsTest -Dardusim.regenerateDocs=true}.
 */
class ConfigDocsTest {

    @Test
    void docsConfigMdIsCurrent() throws IOException {
        Path file = ConfigDocs.DEFAULT_FILE;
        String generated = ConfigDocs.markdown();
        if (Boolean.getBoolean("ardusim.regenerateDocs")) {
            Files.writeString(file, generated, StandardCharsets.UTF_8);
        }
        assertThat(file).as("docs/config.md (run from the project root)").exists();
        assertThat(Files.readString(file, StandardCharsets.UTF_8))
                .as("docs/config.md is stale; regenerate with "
                        + "mvn -q -o test -Dtest=ConfigDocsTest -Dardusim.regenerateDocs=true")
                .isEqualTo(generated);
    }

    @Test
    void everyKeyAppearsInTheDocsWithItsDefault() {
        String md = ConfigDocs.markdown();
        for (ConfigKey k : ConfigKeys.all()) {
            assertThat(md).contains("| `" + k.name() + "` |");
        }
        assertThat(md).contains("| `radio.bufferBytes` | integer | `163840` bytes |");
        assertThat(md).contains("| `collision.periodS` | number | `0.5` s | > 0 and ≤ 60 s |");
    }

    @Test
    void theDefaultFileShownInTheDocsLoadsAsTheDefaults() throws ConfigException {
        String md = ConfigDocs.markdown();
        int start = md.indexOf("```json\n") + "```json\n".length();
        String json = md.substring(start, md.indexOf("```", start));
        assertThat(ExperimentConfig.parse("docs", json)).isEqualTo(ExperimentConfig.defaults());
    }

    @Test
    void mainWritesThePageToTheGivenFile(@org.junit.jupiter.api.io.TempDir Path dir) throws IOException {
        Path target = dir.resolve("config.md");
        ConfigDocs.main(new String[] {target.toString()});
        assertThat(Files.readString(target)).isEqualTo(ConfigDocs.markdown());
    }
}
