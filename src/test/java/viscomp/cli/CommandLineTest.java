package viscomp.cli;

import static viscomp.testing.Cli.run;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import viscomp.testing.Cli;

class CommandLineTest {
    @TempDir
    Path dir;

    @Test
    void labsListsEveryLabWithItsModes() {
        Cli.Result r = run("labs");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("textured-quad") && r.out().contains("texture-object"), r.out());
        assertTrue(r.out().contains("vertex-colours"), "modes are listed: " + r.out());
    }

    @Test
    void anUnknownLabIsBadInputNamingTheKnownOnes() {
        Path png = dir.resolve("x.png");
        Cli.Result r = run("snapshot", "no-such-lab", "--out", png.toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("no-such-lab") && r.err().contains("textured-quad"), r.err());
        assertFalse(r.err().contains("\tat "), "no stack trace without --verbose: " + r.err());
        assertFalse(Files.exists(png));
    }

    @Test
    void anUnknownModeIsBadInputNamingTheValidOnes() {
        Cli.Result r = run("snapshot", "textured-quad", "--mode", "sideways", "--out", dir.resolve("x.png").toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("sideways") && r.err().contains("vertex-colours"), r.err());
    }

    @Test
    void aMissingTextureIsBadInputNamingTheFileAndLeavesNoOutput() {
        Path png = dir.resolve("x.png");
        Cli.Result r = run("snapshot", "textured-quad", "--texture", "nowhere/Day.png", "--out", png.toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("nowhere/Day.png"), r.err());
        assertEquals(1, r.err().strip().lines().count(), "one line: " + r.err());
        assertFalse(Files.exists(png));
    }

    @Test
    void aMalformedSizeIsBadInput() {
        Cli.Result r = run("snapshot", "textured-quad", "--size", "12by3", "--out", dir.resolve("x.png").toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("12by3"), r.err());
    }

    @Test
    void anUnknownOptionIsBadUsage() {
        assertEquals(2, run("labs", "--frobnicate").code());
    }
}
