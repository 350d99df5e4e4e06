from tubenet_cli.cli import main

main()
