package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Properties;
import org.bytedeco.javacpp.Pointer;
import org.junit.jupiter.api.Test;

class NativeMemoryTest {
    @Test
    void turnsTheResidentMemoryGuardOffWhenUnset() {
        Properties p = new Properties();
        NativeMemory.configure(p);
        assertEquals("0", p.getProperty("org.bytedeco.javacpp.maxPhysicalBytes"));
    }

    @Test
    void keepsAUsersSettingInEitherSpelling() {
        Properties camel = new Properties();
        camel.setProperty("org.bytedeco.javacpp.maxPhysicalBytes", "4g");
        NativeMemory.configure(camel);
        assertEquals("4g", camel.getProperty("org.bytedeco.javacpp.maxPhysicalBytes"));
        Properties lower = new Properties();
        lower.setProperty("org.bytedeco.javacpp.maxphysicalbytes", "4g");
        NativeMemory.configure(lower);
        assertEquals(null, lower.getProperty("org.bytedeco.javacpp.maxPhysicalBytes"));
    }

    /** In a fresh JVM, configured before JavaCPP loads, JavaCPP reads the setting. */
    @Test
    void javaCppSeesTheSettingInAFreshProcess() throws IOException, InterruptedException {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"), Probe.class.getName())
                .redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).trim();
        assertEquals(0, p.waitFor(), out);
        assertEquals("0", out);
    }

    /** Run by {@link #javaCppSeesTheSettingInAFreshProcess}: configures, then prints JavaCPP's limit. */
    static final class Probe {
        public static void main(String[] args) {
            NativeMemory.configure(System.getProperties());
            System.out.println(Pointer.maxPhysicalBytes());
        }
    }
}
