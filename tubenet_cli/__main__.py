from tubenet_cli.cli import run

run()
