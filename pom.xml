<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>uk.ac.cardiff.viscomp</groupId>
  <artifactId>viscomp-labs</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <name>viscomp-labs</name>
  <description>Texture-mapping labs in JOGL and a recursive ray tracer in pure Java, for a Visual Computing module.</description>

  <properties>
    <!-- The Java release, once: the compiler plugin reads it, the enforcer requires at least this JDK. -->
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <jogl.version>2.6.0</jogl.version>
    <jackson.version>2.21.4</jackson.version>
    <jmh.version>1.37</jmh.version>
    <!-- CI sets this to true: then a GL test without a display fails instead of being skipped. -->
    <viscomp.gl.required>false</viscomp.gl.required>
    <!-- Used by the skeleton's own pom too; the grading listener reads it. -->
    <viscomp.grading.out>${project.build.directory}/grading</viscomp.grading.out>
    <!-- The main class, once: exec:java reads this property, and the runnable jar's manifest names it. -->
    <exec.mainClass>viscomp.cli.Main</exec.mainClass>
    <!-- The build's start as an instant: ConsoleScore ignores a results.json older than this run. -->
    <maven.build.timestamp.format>yyyy-MM-dd'T'HH:mm:ss'Z'</maven.build.timestamp.format>
    <!-- Surefire's own lines per test class and its stack traces on the console: off (the grading listener prints a
         line per class and ConsoleScore the failures and the score); -Dviscomp.verbose=true turns them back on. -->
    <viscomp.surefire.quiet>true</viscomp.surefire.quiet>
    <viscomp.verbose>false</viscomp.verbose>
    <viscomp.enforcePluginVersions.skip>true</viscomp.enforcePluginVersions.skip>
  </properties>

  <dependencyManagement>
    <dependencies>
      <dependency>
        <groupId>org.junit</groupId>
        <artifactId>junit-bom</artifactId>
        <version>5.14.5</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <dependencies>
    <!-- JOGL: the -main artifacts pull the natives for every platform; the shaded jar carries them. -->
    <dependency>
      <groupId>org.jogamp.jogl</groupId>
      <artifactId>jogl-all-main</artifactId>
      <version>${jogl.version}</version>
    </dependency>
    <dependency>
      <groupId>org.jogamp.gluegen</groupId>
      <artifactId>gluegen-rt-main</artifactId>
      <version>${jogl.version}</version>
    </dependency>
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
      <version>4.7.7</version>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.dataformat</groupId>
      <artifactId>jackson-dataformat-yaml</artifactId>
      <version>${jackson.version}</version>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
      <version>${jackson.version}</version>
    </dependency>
    <dependency>
      <groupId>org.knowm.xchart</groupId>
      <artifactId>xchart</artifactId>
      <version>3.8.8</version>
    </dependency>
    <dependency>
      <groupId>me.tongfei</groupId>
      <artifactId>progressbar</artifactId>
      <version>0.10.2</version>
    </dependency>
    <!-- The grading report, target/grading/report.html (viscomp.grading.HtmlReport). -->
    <dependency>
      <groupId>com.j2html</groupId>
      <artifactId>j2html</artifactId>
      <version>1.6.0</version>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
    <!-- The grading listener (src/test/java, viscomp.grading.junit) implements the JUnit Platform launcher API. -->
    <dependency>
      <groupId>org.junit.platform</groupId>
      <artifactId>junit-platform-launcher</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>net.jqwik</groupId>
      <artifactId>jqwik</artifactId>
      <version>1.9.3</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <finalName>viscomp-labs</finalName>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
      </resource>
      <!-- The labs' images travel inside the jar too, so `java -jar` works from any folder. -->
      <resource>
        <directory>textures</directory>
        <targetPath>textures</targetPath>
        <excludes>
          <exclude>README.md</exclude>
        </excludes>
      </resource>
    </resources>
    <!-- Every plugin the build uses has its version here, the default lifecycle's too (clean, resources, jar,
         install, deploy, site), so a build does not change with the Maven it runs on; the enforcer checks it. -->
    <pluginManagement>
      <plugins>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-clean-plugin</artifactId>
          <version>3.4.0</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-resources-plugin</artifactId>
          <version>3.3.1</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-jar-plugin</artifactId>
          <version>3.4.2</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-install-plugin</artifactId>
          <version>3.1.3</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-deploy-plugin</artifactId>
          <version>3.1.3</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-site-plugin</artifactId>
          <version>3.21.0</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-project-info-reports-plugin</artifactId>
          <version>3.9.0</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-help-plugin</artifactId>
          <version>3.5.1</version>
        </plugin>
        <plugin>
          <groupId>org.codehaus.mojo</groupId>
          <artifactId>build-helper-maven-plugin</artifactId>
          <version>3.6.2</version>
        </plugin>
      </plugins>
    </pluginManagement>
    <plugins>
      <!-- The formatter: `mvn spotless:apply` formats, CI runs `mvn spotless:check`. Not bound to a phase, so a
           student's `mvn test` never fails on layout. Eclipse's formatter with the checked-in profile: 140 columns,
           wrapped lines and one-line bodies kept as written, comments (and so the STUB lines) left alone. -->
      <plugin>
        <groupId>com.diffplug.spotless</groupId>
        <artifactId>spotless-maven-plugin</artifactId>
        <version>3.11.0</version>
        <configuration>
          <java>
            <includes>
              <include>src/main/java/**/*.java</include>
              <include>src/test/java/**/*.java</include>
              <include>src/jmh/java/**/*.java</include>
            </includes>
            <eclipse>
              <file>${project.basedir}/.spotless/eclipse-java.xml</file>
            </eclipse>
            <removeUnusedImports/>
            <trimTrailingWhitespace/>
            <endWithNewline/>
          </java>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-enforcer-plugin</artifactId>
        <version>3.5.0</version>
        <executions>
          <execution>
            <id>enforce-build-environment</id>
            <goals><goal>enforce</goal></goals>
            <configuration>
              <rules>
                <requireJavaVersion>
                  <version>[${maven.compiler.release},)</version>
                </requireJavaVersion>
                <requireMavenVersion>
                  <version>[3.8.7,)</version>
                </requireMavenVersion>
              </rules>
            </configuration>
          </execution>
          <!-- The plugin-versions rule costs about half a second of every build: CI checks it (profile ci, below). -->
          <execution>
            <id>enforce-plugin-versions</id>
            <goals><goal>enforce</goal></goals>
            <configuration>
              <skip>${viscomp.enforcePluginVersions.skip}</skip>
              <rules>
                <requirePluginVersions>
                  <message>every plugin needs its version in pom.xml (pluginManagement for the default lifecycle's)</message>
                </requirePluginVersions>
              </rules>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
        <configuration>
          <!-- Recompile only the sources that changed since their classes were written (the flag reads backwards:
               true recompiles the whole module, and the tests too, after any change). A student's edit inside a
               method then costs one file; after renaming or deleting a class or changing a constant, mvn clean. -->
          <useIncrementalCompilation>false</useIncrementalCompilation>
          <compilerArgs>
            <arg>-Xlint:all,-serial,-processing</arg>
          </compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.4</version>
        <configuration>
          <!-- One JVM for the whole run, so GL tests share the display and contexts are made once per class. -->
          <forkCount>1</forkCount>
          <reuseForks>true</reuseForks>
          <!-- The limit for the whole run: runaway student code cannot hold the grader forever. -->
          <forkedProcessTimeoutInSeconds>1500</forkedProcessTimeoutInSeconds>
          <trimStackTrace>true</trimStackTrace>
          <!-- Failures do not stop the build here: the grading execution below prints the score after Surefire's
               summary, as the last lines, and then fails the build if a test failed, none ran, or the run broke off. -->
          <testFailureIgnore>true</testFailureIgnore>
          <statelessTestsetInfoReporter implementation="org.apache.maven.plugin.surefire.extensions.SurefireStatelessTestsetInfoReporter">
            <disable>${viscomp.surefire.quiet}</disable>
          </statelessTestsetInfoReporter>
          <argLine>-Xmx4g -Djava.awt.headless=false</argLine>
          <systemPropertyVariables>
            <viscomp.gl.required>${viscomp.gl.required}</viscomp.gl.required>
            <viscomp.grading.out>${viscomp.grading.out}</viscomp.grading.out>
            <viscomp.project.dir>${project.basedir}</viscomp.project.dir>
            <viscomp.grading.console>progress</viscomp.grading.console>
            <viscomp.verbose>${viscomp.verbose}</viscomp.verbose>
            <viscomp.grading.groups>${groups}</viscomp.grading.groups>
            <viscomp.grading.test>${test}</viscomp.grading.test>
          </systemPropertyVariables>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <version>3.6.4</version>
        <configuration>
          <cleanupDaemonThreads>false</cleanupDaemonThreads>
        </configuration>
        <executions>
          <!-- Right after Surefire (same phase, declared after it): the score as the last lines of mvn test, and the
               build's verdict (viscomp.grading.ConsoleScore). Skipped with the tests. -->
          <execution>
            <id>grading</id>
            <phase>test</phase>
            <goals><goal>java</goal></goals>
            <configuration>
              <mainClass>viscomp.grading.ConsoleScore</mainClass>
              <arguments>
                <argument>--results</argument>
                <argument>${viscomp.grading.out}/results.json</argument>
                <argument>--project</argument>
                <argument>${project.basedir}</argument>
                <argument>--since</argument>
                <argument>${maven.build.timestamp}</argument>
              </arguments>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <version>3.6.0</version>
        <executions>
          <execution>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <filters>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>META-INF/MANIFEST.MF</exclude>
                    <exclude>module-info.class</exclude>
                    <exclude>META-INF/versions/*/module-info.class</exclude>
                  </excludes>
                </filter>
              </filters>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>${exec.mainClass}</mainClass>
                  <manifestEntries>
                    <Multi-Release>true</Multi-Release>
                  </manifestEntries>
                </transformer>
              </transformers>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>

  <profiles>
    <!-- CI (the environment variable CI=true, as .ci/run has it): the checks a student's loop need not pay for. -->
    <profile>
      <id>ci</id>
      <activation>
        <property>
          <name>env.CI</name>
          <value>true</value>
        </property>
      </activation>
      <properties>
        <viscomp.enforcePluginVersions.skip>false</viscomp.enforcePluginVersions.skip>
      </properties>
    </profile>
    <!-- -Dviscomp.verbose=true: Surefire's own console lines and stack traces as well, and the tests' diagnostic prints. -->
    <profile>
      <id>verbose</id>
      <activation>
        <property>
          <name>viscomp.verbose</name>
          <value>true</value>
        </property>
      </activation>
      <properties>
        <viscomp.surefire.quiet>false</viscomp.surefire.quiet>
      </properties>
    </profile>
    <!-- JMH microbenchmarks (src/jmh/java): mvn -Pjmh compile, then run org.openjdk.jmh.Main on the test
         class path (README, "Accuracy"), or mvn -Pjmh -DskipTests package and run it from the jar (README,
         "Acceleration"). Only in this profile, so the normal build, the tests and the jar are unaffected. -->
    <profile>
      <id>jmh</id>
      <dependencies>
        <dependency>
          <groupId>org.openjdk.jmh</groupId>
          <artifactId>jmh-core</artifactId>
          <version>${jmh.version}</version>
        </dependency>
        <dependency>
          <groupId>org.openjdk.jmh</groupId>
          <artifactId>jmh-generator-annprocess</artifactId>
          <version>${jmh.version}</version>
        </dependency>
      </dependencies>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>build-helper-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>add-jmh-sources</id>
                <phase>generate-sources</phase>
                <goals><goal>add-source</goal></goals>
                <configuration>
                  <sources>
                    <source>src/jmh/java</source>
                  </sources>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
